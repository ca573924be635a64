#pragma once
// One trial in memory: physics (or shared physics), sensors, the recording a lab would have,
// the calibration of that recording, and the comparison with the truth. Thread-safe: a trial
// owns everything it makes and only reads the shared physics.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/io/mapping_file.hpp"
#include "gyrorig/io/truth_files.hpp"
#include "gyrorig/pipeline/calibration_inputs.hpp"
#include "gyrorig/pipeline/frames.hpp"
#include "gyrorig/pipeline/physics.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/accel_static.hpp"
#include "gyrorig/sensors/suite.hpp"
#include "gyrorig/sim/imu_kinematics.hpp"

namespace gyrorig::pipeline {

// What the sensors and the logger made of the motion, with the truth each gyro hides.
struct SensorsResult {
  sensors::SuiteRecording recording;
  std::vector<sensors::PotStaticRow> pot_static;
  // With sensors.pot_static.accelerometer: the accelerometer at the holds and on six faces.
  std::optional<sensors::AccelStatic> accel_static;
  std::vector<io::GyroTruth> gyro_truth;  // every gyro channel, in recording order
};

// Runs the scene's sensors and logger on the physics with `seed`. Throws core::InputError
// (key path under sensors.) for a sensor spec the internal rate cannot carry. The board's
// placement and gravity (`imu`) are needed when the scene records the accelerometer at the
// static holds (std::logic_error without them).
SensorsResult record_sensors(const scene::Scene& scene, const sensors::MotionTruth& motion,
                             std::uint64_t seed, const sim::ImuGeometry* imu = nullptr);

// The recording as its files would hold it (recording.csv, recording.json, pot_static.csv),
// in memory: calibration_inputs on it gives what reading the files gives.
LabRecording lab_recording(const scene::Scene& scene, const SensorsResult& sensors);

// One calibration method's estimate of a channel against the truth (each field's name in the files:
// comparison_fields.hpp).
struct MethodComparison {
  // histogram_mode, least_squares, total_least_squares, integrated, anharmonic (when estimated)
  std::string method;
  double scale_V_per_dps = 0.0;
  double error_V_per_dps = 0.0;  // estimate - truth
  double relative_error_pct = 0.0;
  double ci95_lo_V_per_dps = 0.0, ci95_hi_V_per_dps = 0.0;
  bool covers = false;  // the 95 % interval holds the truth
};

struct ChannelComparison {
  std::string channel;
  double truth_scale_V_per_dps = 0.0;  // along the pivot axis
  double truth_zero_bias_V = 0.0;      // the output at rest
  std::vector<MethodComparison> methods;
  // The same methods against the encoder, when the recording has one (else empty).
  std::vector<MethodComparison> encoder_methods;
  // Least squares over every reference at once (calib's all_references), when the recording
  // has more than one and they could be combined (else empty).
  std::vector<MethodComparison> all_references_methods;
  double zero_bias_V = 0.0;
  double zero_bias_error_V = 0.0;
  core::Verdict verdict = core::Verdict::kNoDatasheet;
  core::Polarity polarity = core::Polarity::kUnknown;
  const MethodComparison* method(const std::string& name) const;  // nullptr if absent
};

struct TruthComparison {
  std::vector<ChannelComparison> channels;  // the calibrated gyros, in calibration order
  const ChannelComparison* channel(const std::string& name) const;  // nullptr if absent
};

// Every calibrated gyro against its channel's truth. Throws std::logic_error for a
// calibrated channel with no truth (a calibration of another trial).
TruthComparison compare_with_truth(const std::vector<io::GyroTruth>& truth,
                                   const calib::CalibrationResult& calibration);

struct TrialOptions {
  calib::CalibrationOptions calibration;     // filter, threshold, bootstrap, seed
  io::InputMapping mapping;                  // normally empty: everything from the recording
  bool calibrate = true;                     // false: physics and sensors only
  std::optional<std::uint64_t> sensor_seed;  // default: the scene's seed
  std::shared_ptr<const Physics> physics;    // given: used as is (trials sharing a rig)
  PhysicsCache* cache = nullptr;             // else from here, when set
  ProgressFn progress;                       // the physics' progress, 0..1
  std::vector<double> frame_times_s;         // the camera's frames to describe (no GL)
};

struct TrialResult {
  scene::Scene scene;
  std::shared_ptr<const Physics> physics;
  SensorsResult sensors;
  std::optional<LoadedInputs> inputs;  // with calibrate
  std::optional<calib::CalibrationResult> calibration;
  std::optional<TruthComparison> comparison;
  std::vector<TrialFrame> frames;  // at options.frame_times_s
};

TrialResult run_trial(const scene::Scene& scene, const TrialOptions& options = {});

}  // namespace gyrorig::pipeline
