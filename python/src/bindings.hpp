#pragma once
// One function per part of the module (module.cpp calls them in order).
#include "common.hpp"

namespace gyrorig::python {

void bind_scene(py::module_& m);
void bind_trial(py::module_& m);
void bind_calibration(py::module_& m);
void bind_recording(py::module_& m);
void bind_render(py::module_& m);
void bind_sweep(py::module_& m);
void bind_validate(py::module_& m);
void bind_design(py::module_& m);

}  // namespace gyrorig::python
