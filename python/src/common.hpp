#pragma once
// What every binding file shares: the module's errors (gyrorig.InputError with file, line and
// key), numpy views of memory a C++ object owns, nlohmann::json as Python objects, and
// running long work with the GIL released while Ctrl-C stays heard.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <atomic>
#include <nlohmann/json.hpp>
#include <string>

#include "gyrorig/core/error.hpp"

namespace gyrorig::python {

namespace py = pybind11;

// Creates gyrorig.InputError (a ValueError) and maps core::InputError, core::Interrupted and
// the renderer's GlUnavailable onto Python exceptions.
void register_errors(py::module_& m);

// A core::InputError for a keyword argument of a Python call, e.g. key "calibrate(cutoff_Hz)".
[[noreturn]] void input_error(const std::string& key, const std::string& message);

// A read-only 1-D float64 array over n doubles that `owner` keeps alive (no copy).
py::array_t<double> array_view(const double* data, Eigen::Index n, py::handle owner);
// A fresh array holding a copy.
py::array_t<double> array_copy(const double* data, Eigen::Index n);

// Any array-like of numbers as a finite float64 vector; InputError naming `key` otherwise.
Eigen::VectorXd to_vector(py::handle values, const std::string& key);

// A file's path (str or os.PathLike), or its content as a dict: the dict is written as JSON,
// which YAML reads, and read as "<WHAT dict>" with a relative base scene under the working
// folder. TypeError for anything else.
template <class Spec, class FromText, class FromFile>
Spec read_path_or_dict(py::handle path_or_dict, const std::string& what, FromText from_text,
                       FromFile from_file) {
  if (py::isinstance<py::dict>(path_or_dict)) {
    const std::string text =
        py::module_::import("json").attr("dumps")(path_or_dict).template cast<std::string>();
    const std::string cwd = py::module_::import("os").attr("getcwd")().template cast<std::string>();
    return from_text(text, "<" + what + " dict>", cwd);
  }
  if (!py::isinstance<py::str>(path_or_dict) &&
      !py::isinstance(path_or_dict, py::module_::import("os").attr("PathLike"))) {
    throw py::type_error(what + "(path_or_dict): a path or a dict, not " +
                         py::str(path_or_dict.get_type()).template cast<std::string>());
  }
  return from_file(py::str(path_or_dict).template cast<std::string>());
}

// JSON as dicts, lists, str, int, float, bool and None.
py::object json_to_python(const nlohmann::json& j);

// A long call's cancellation: set from the waiting thread when Ctrl-C arrives; work polls it.
struct Cancel {
  std::atomic<bool> requested{false};
  // Throws core::Interrupted when Ctrl-C arrived (called from the worker, GIL not held).
  void poll() const;
};

}  // namespace gyrorig::python
