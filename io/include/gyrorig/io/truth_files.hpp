#pragma once
// The ground truth beside a recording: truth.csv (the trajectory and the IMU's true rate and
// specific force) and truth.json (the rig's constants, the paper's linear model against
// Simbody, every as-built sensor parameter). Layouts in docs/formats.md.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/suite.hpp"
#include "gyrorig/sim/rig_constants.hpp"
#include "gyrorig/sim/truth_trace.hpp"

namespace gyrorig::io {

// What the calibration of one gyro channel should find: the as-built sensitivity along the
// pivot axis (the misalignment included) at the swing's temperature, and the output at rest
// (the bias drift of the hold at the stopper included); the sensitivity at the datasheet's
// reference temperature beside it.
struct GyroTruth {
  std::string name;  // the channel, e.g. idg300_gyro_y
  int index = 0;     // the board's gyro axis
  double pivot_scale_V_per_dps = 0.0;
  double pivot_scale_at_reference_V_per_dps = 0.0;
  double swing_temperature_C = 0.0;
  double rest_zero_rate_V = 0.0;
  double rest_drift_mean_dps = 0.0;
  double drift_mean_dps = 0.0;
};

// How far the paper's linear model drifts from the nonlinear run, over the first ten damped
// periods after the release and over the whole trial.
struct SecondOrderComparison {
  double omega_n_rad_s = 0.0, zeta = 0.0, damped_period_s = 0.0, compared_first_s = 0.0;
  double theta_rms_error_first_deg = 0.0, theta_max_error_first_deg = 0.0;
  double theta_max_error_deg = 0.0;
};

// truth.csv's text: t_s, theta_deg, omega_dps, alpha_dps2, imu_w*_dps, imu_f*_m_s2.
std::string truth_csv(const sim::TruthTrace& t);

// truth.json's "sensors" section: every channel's as-built parameters, the logger, the board
// and the static calibration's holds.
nlohmann::json sensors_truth_json(const scene::Scene& scene, const sensors::SuiteRecording& rec,
                                  const std::vector<sensors::PotStaticRow>& rows,
                                  const std::vector<GyroTruth>& gyros, double rate_Hz);

// truth.json's content.
nlohmann::json truth_json(const scene::Scene& scene, const sim::TruthTrace& trace,
                          double truth_rate_Hz, const sim::RigConstants& constants,
                          const SecondOrderComparison& second_order, nlohmann::json sensors);

}  // namespace gyrorig::io
