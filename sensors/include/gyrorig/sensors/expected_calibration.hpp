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
  // The sensitivity to the pendulum's rate during the swing: the as-built scale at the board's
  // temperature on the swing, times the sensing vector's component along the pivot. A
  // calibration measures the gyro as it runs; a board 1 degC below the datasheet's reference
  // at 0.03 %/degC is 0.03 % less sensitive, and labelling the run with the reference's scale
  // made that look like an error of every method (docs/calibrate.md, "The floor of the method").
  double pivot_scale_V_per_dps = 0.0;
  // The same at the reference temperature (the datasheet's condition).
  double pivot_scale_at_reference_V_per_dps = 0.0;
  // The swing's temperature: its mean over the samples after the release weighted by the
  // sensed rate squared, so that a least-squares line through a warming swing (its slope is
  // sum k(t) w^2 / sum w^2) has exactly the scale at it.
  double swing_temperature_C = 0.0;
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
