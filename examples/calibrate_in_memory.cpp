// Calibrate a recording in memory: simulate the paper's rig, take what its logger recorded,
// and find each gyro's scale factor Kc and zero bias ZB, with no file written or read.
#include <cstdio>
#include <exception>

#include "gyrorig/pipeline/trial.hpp"

int main(int argc, char** argv) {
  using namespace gyrorig;
  try {
    const scene::Scene s = scene::load_scene(argc > 1 ? argv[1] : scene::default_scene_path());
    pipeline::TrialOptions only_sensors;
    only_sensors.calibrate = false;
    const pipeline::TrialResult trial = pipeline::run_trial(s, only_sensors);
    // What a lab's logger holds, then calib's input made of it, then the calibration.
    const pipeline::LoadedInputs inputs =
        pipeline::calibration_inputs(pipeline::lab_recording(s, trial.sensors), {});
    const calib::CalibrationResult result = calib::calibrate(inputs.input, {});
    for (const auto& g : result.gyros) {
      std::printf("%s: Kc = %.4f mV/(deg/s) [%.4f, %.4f] (least squares), ZB = %.4f V\n",
                  g.name.c_str(), g.least_squares.value * 1e3, g.least_squares.ci95_lo * 1e3,
                  g.least_squares.ci95_hi * 1e3, g.zero_bias_V.value);
    }
    return 0;
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "calibrate_in_memory: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calibrate_in_memory: failed: %s\n", e.what());
    return 1;
  }
}
