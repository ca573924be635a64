#pragma once
// The as-built truth of each rate-table figure of merit (calib/rate_figures.hpp,
// misalignment.hpp, rest_noise.hpp) from the gyro's spec, for the certificate's "against the
// truth": what a perfect calibration of the as-built gyro finds, each by the estimate's own
// definition. docs/campaigns.md, "Figures of merit".
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "gyrorig/calib/rate_figures.hpp"
#include "gyrorig/calib/rate_steps.hpp"
#include "gyrorig/sensors/suite_spec.hpp"

namespace gyrorig::pipeline {

struct RateFiguresTruth {
  // Along the channel's own board axis: the conditions' own-axis scale, or the scale times
  // the sensing vector's own component.
  double zero_rate_scale_V_per_dps = 0.0;
  double line_scale_V_per_dps = 0.0;  // line_scale_truth_V_per_dps over the steps
  // Both by fit_rate_polynomial, nonlinearity and scale_asymmetry on the step means of the
  // as-built transfer without noise: zero_rate_scale (x + k x^3) (1 +- asymmetry / 2), plus
  // the g-sensitivity's response to the centripetal specific force when an arm is given.
  double nonlinearity_ppm_fs = 0.0;
  double asymmetry_ppm = 0.0;
  // The noiseless cubic the nonlinearity is taken on (no covariance): a campaign takes the
  // nonlinearity of its trials' mean cubic, and its truth on the mean of these.
  calib::RatePolynomial polynomial;
  // The sensing vector (sensors::sensing_vector) over its own component.
  Eigen::Vector3d T_row = Eigen::Vector3d::Zero();
  // (b(+u) - b(-u)) / (2 g) / K along each board axis: the board-frame g-sensitivity (the
  // chip's turned by the misalignment) over the sensing vector's own component.
  std::array<double, 3> g_sensitivity_dps_per_g{0.0, 0.0, 0.0};
  double angle_random_walk_deg_per_rth = 0.0;  // 60 noise_density_dps_per_rtHz
  // What the logger records of it (logged_angle_random_walk_deg_per_rth, below); NaN when
  // not computed (sensor_figures_truth, a gyro off the table's axis).
  double angle_random_walk_as_logged_deg_per_rth = std::numeric_limits<double>::quiet_NaN();
  double bias_instability_dps = 0.0;  // the spec's flicker floor B
};

// What the truth depends on beyond the gyro's spec.
struct RateFiguresConditions {
  int degree = 3;  // the polynomial's, as the estimate's
  // The own-axis scale as built at the run's temperature (sensors' expected calibration:
  // truth.json's pivot_scale_V_per_dps); NaN: scale_V_per_dps times the sensing vector's own
  // component, at the reference temperature (the shipped scene's board at 24 degC against
  // 25 degC: 306 ppm apart).
  double own_axis_scale_V_per_dps = std::numeric_limits<double>::quiet_NaN();
  // The board's offset from the table's axis in the board's frame (radial, m); zero gives
  // the gyro's own figures, nonzero what a perfect calibration on that table finds: the
  // centripetal -omega^2 arm meets the g-sensitivity in an output even in the rate, which the
  // asymmetry's two lines and the polynomial's even terms see (the shipped scene's 0.05 m
  // with the IDG-300's 0.1 (deg/s)/g along the arm: -93 ppm of asymmetry). In an aggregate
  // initialiser write Eigen::Vector3d::Zero(), not {}: Eigen leaves {} uninitialised.
  Eigen::Vector3d arm_board_m = Eigen::Vector3d::Zero();
};

// The figures that do not depend on the steps or the conditions (T_row, the g-sensitivity,
// the noise), the rest left zero: what a gyro off the table's axis contributes.
RateFiguresTruth sensor_figures_truth(const sensors::GyroAxisSpec& axis,
                                      const std::array<double, 3>& misalignment_deg);

// The angle random walk of the gyro's white noise as the logger records it, in deg/sqrt(h):
// the white rate noise (density N, drawn at internal_rate_Hz) through the gyro's output filter
// and the logger's anti-alias filter, then taken every D = internal / logger rate samples with
// nothing to stop the band above the logger's Nyquist frequency folding in, plus the ADC's
// rounding (lsb^2 / 12 a sample, white once the noise spans an lsb). For the decimated
// sequence the white density is N^2 D sum_m R_h(m D), R_h the filters' impulse response's
// autocorrelation at the internal rate: D N^2 with no filter, N^2 as D h's correlation time
// grows. The IDG-300 preset at 2000 Hz through its 140 Hz filter into a 200 Hz logger: about
// 1.36 N, and with the 12-bit lsb 1.59 N (the recording reads 2 % under that: Sheppard's
// lsb^2 / 12 is exact only once the noise spans several lsb, and it spans 0.45). D is rounded to a
// whole number of samples (the logger's interpolation between samples at a ratio that is not whole
// is not modelled).
double logged_angle_random_walk_deg_per_rth(const sensors::GyroAxisSpec& axis,
                                            const sensors::LoggerSpec& logger,
                                            double internal_rate_Hz, double scale_V_per_dps);

// Throws core::InputError when the steps cannot give the figures (calib/rate_figures.hpp:
// too few distinct rates, on one side).
RateFiguresTruth rate_figures_truth(const sensors::GyroAxisSpec& axis,
                                    const std::array<double, 3>& misalignment_deg,
                                    const std::vector<calib::RateStepWindow>& steps,
                                    const RateFiguresConditions& conditions = {});

}  // namespace gyrorig::pipeline
