#include "common.hpp"

#include <cmath>
#include <regex>

#include "gyrorig/core/interrupt.hpp"
#include "gyrorig/renders_gl/renderer.hpp"

namespace gyrorig::python {

namespace {

// Made once and never freed: the module cannot be unloaded, and a static py::object would be
// destroyed after the interpreter is gone.
PyObject* g_input_error = nullptr;

py::object none_or(const std::string& s) { return s.empty() ? py::none() : py::object(py::str(s)); }

// The place of an error. scenes/ (and a few readers) put it in the one-line message alone,
// as "FILE:LINE: KEY: message" or "FILE (--set): KEY: message" (scenes/README.md), so it is
// read back from there when the error does not carry it.
core::Where where_of(const core::InputError& e) {
  if (!e.where().file.empty() || !e.where().key.empty() || e.where().line > 0) return e.where();
  static const std::regex kPlace(R"(^(.+?)(?::(\d+)| \(--set\)): (?:([A-Za-z_][\w.\[\]]*): )?)");
  std::smatch match;
  const std::string text = e.what();
  core::Where w;
  if (!std::regex_search(text, match, kPlace)) return w;
  w.file = match[1];
  if (match[2].matched) w.line = std::stoi(match[2]);
  if (match[3].matched) w.key = match[3];
  return w;
}

void raise_input_error(const core::InputError& e) {
  const core::Where w = where_of(e);
  py::object error = py::reinterpret_borrow<py::object>(g_input_error)(py::str(e.what()));
  error.attr("file") = none_or(w.file);
  error.attr("line") = w.line > 0 ? py::object(py::int_(w.line)) : py::none();
  error.attr("key") = none_or(w.key);
  error.attr("message") = py::str(e.message().empty() ? std::string(e.what()) : e.message());
  PyErr_SetObject(g_input_error, error.ptr());
}

}  // namespace

void register_errors(py::module_& m) {
  g_input_error = PyErr_NewExceptionWithDoc(
      "gyrorig.InputError",
      "Input gyrorig cannot use: a scene key out of range, a wrong type, NaN, arrays of "
      "different lengths, a recording that cannot be calibrated.\n\n"
      "Attributes: file, line (None when not from a file), key (the dotted key path or the "
      "keyword argument, None when none) and message (without the place).",
      PyExc_ValueError, nullptr);
  py::object cls = py::reinterpret_borrow<py::object>(g_input_error);
  // Class-level defaults, so an InputError raised from Python has the attributes too.
  for (const char* name : {"file", "line", "key", "message"}) cls.attr(name) = py::none();
  m.add_object("InputError", cls);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      raise_input_error(e);
    } catch (const core::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const renders::GlUnavailable& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

void input_error(const std::string& key, const std::string& message) {
  throw core::InputError(core::Where{"", 0, key}, message);
}

py::array_t<double> array_view(const double* data, Eigen::Index n, py::handle owner) {
  py::array_t<double> a({static_cast<py::ssize_t>(n)}, {static_cast<py::ssize_t>(sizeof(double))},
                        data, owner);
  // The memory is the result's: reading it is free, changing it would change the result.
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array_t<double> array_copy(const double* data, Eigen::Index n) {
  py::array_t<double> a(static_cast<py::ssize_t>(n));
  std::copy(data, data + n, a.mutable_data());
  return a;
}

Eigen::VectorXd to_vector(py::handle values, const std::string& key) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  } catch (const py::error_already_set&) {
  }
  if (!a) {
    PyErr_Clear();
    input_error(key, "expected an array of numbers, got " +
                         std::string(py::str(py::type::handle_of(values).attr("__name__"))));
  }
  if (a.ndim() != 1)
    input_error(key, "expected a 1-D array, got " + std::to_string(a.ndim()) + "-D");
  Eigen::VectorXd v(a.shape(0));
  const double* p = a.data();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(p[i])) {
      input_error(key, "element " + std::to_string(i) + " is " + std::to_string(p[i]) +
                           ": every value must be finite");
    }
    v[i] = p[i];
  }
  return v;
}

py::object json_to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& e : j) out.append(json_to_python(e));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;  // keeps nlohmann's (sorted) key order, as the file has it
      for (const auto& [k, v] : j.items()) out[py::str(k)] = json_to_python(v);
      return out;
    }
    default:
      return py::none();  // binary and discarded values never occur in gyrorig's JSON
  }
}

void Cancel::poll() const {
  if (requested.load()) throw core::Interrupted();
}

}  // namespace gyrorig::python
