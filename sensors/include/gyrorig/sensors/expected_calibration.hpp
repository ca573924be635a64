#pragma once
// What a perfect calibration of a sensor would find: the labels truth.json carries beside
// the recording. They are properties of the sensor models, so they live here with them;
// pipeline/ and io/ only pass them on.
#include <Eigen/Core>
#include <vector>

#include "gyrorig/sensors/motion_truth.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sensors/suite_spec.hpp"

namespace gyrorig::sensors {

struct GyroExpectation {
  // The sensitivity to the pendulum's rate: the as-built scale times the sensing vector's
  // component along the pivot.
  double pivot_scale_V_per_dps = 0.0;
  // What the output averages to over the hold before the release: the zero-rate output plus
  // the g-sensitivity, the slow bias and the temperature term, at the as-built sensitivity.
  double rest_zero_rate_V = 0.0;
};

// `pivot_I`: the pivot axis (z of the arm frame) in the board frame, a unit vector;
// `rest_drift_dps`: the mean of the output's slow bias over the hold (the recording's).
GyroExpectation expected_gyro_calibration(const BoardSpec& board, int axis_index,
                                          const MotionTruth& m, const Eigen::Vector3d& pivot_I,
                                          double rest_drift_dps);

struct PotStaticExpectation {
  std::vector<double> angles_deg, V;  // the noise-free transfer at the static table's angles
  double fit_slope_V_per_deg = 0.0;   // its least-squares line: what a perfect static
  double fit_intercept_V = 0.0;       // calibration would find
  double V_at_zero = 0.0;
  double slope_V_per_deg_at_zero = 0.0;
};

PotStaticExpectation expected_pot_static(const Potentiometer& pot, const PotStaticSpec& spec);

}  // namespace gyrorig::sensors
