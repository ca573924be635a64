// The gyrorig Python module: the in-memory pipeline with numpy arrays in and out.
#include "bindings.hpp"
#include "gyrorig/core/version.hpp"

PYBIND11_MODULE(gyrorig, m) {
  using namespace gyrorig::python;
  m.doc() =
      "gyrorig: a virtual test rig for calibrating MEMS gyros on a compound pendulum.\n\n"
      "load_scene -> Scene; simulate(scene) -> Trial; calibrate(recording) -> Calibration;\n"
      "run_trial(scene) -> TrialResult; render(scene, times_s=...) -> uint8 (N, H, W, 3);\n"
      "sweep(path) -> rows; design(path) -> design.json's dict. Bad input raises InputError (a "
      "ValueError) with file, line, key.";
  m.attr("__version__") = gyrorig::core::kVersion;
  register_errors(m);
  bind_scene(m);
  bind_recording(m);
  bind_calibration(m);
  bind_trial(m);
  bind_render(m);
  bind_sweep(m);
  bind_validate(m);
  bind_design(m);
}
