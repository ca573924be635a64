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

// JSON as dicts, lists, str, int, float, bool and None.
py::object json_to_python(const nlohmann::json& j);

// A long call's cancellation: set from the waiting thread when Ctrl-C arrives; work polls it.
struct Cancel {
  std::atomic<bool> requested{false};
  // Throws core::Interrupted when Ctrl-C arrived (called from the worker, GIL not held).
  void poll() const;
};

}  // namespace gyrorig::python
