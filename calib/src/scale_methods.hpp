#pragma once
// The scale factor by each method, as point values: the paper's histogram mode (steps 6-7),
// the joint least-squares and Deming lines over the swing, and the integrated form over half
// swings. Their uncertainties come from calibration_bootstrap.
#include <Eigen/Core>
#include <vector>

#include "gyrorig/calib/histogram_mode.hpp"
#include "gyrorig/calib/integrated.hpp"
#include "gyrorig/calib/line_fit.hpp"
#include "gyrorig/calib/pointwise_scale.hpp"
#include "swing_detection.hpp"

namespace gyrorig::calib {

struct PaperScale {
  PointwiseScale pointwise;   // step 6
  Histogram histogram;        // step 7
  double kc_V_per_dps = 0.0;  // the histogram's mode
};

// Steps 6-7 over the swing; throws core::InputError for fewer than 50 samples above the threshold.
PaperScale paper_scale(const Eigen::VectorXd& V_aligned, double zero_bias_V,
                       const Eigen::VectorXd& omega_dps, double min_rate_dps, const Swing& swing);

struct SwingLineFits {
  Eigen::VectorXd V;             // the aligned gyro over the swing
  double x0 = 0.0, y0 = 0.0;     // the shifts the sums are taken about
  std::vector<LineSums> prefix;  // of (omega, V) over the swing, for the bootstrap's blocks
  Line least_squares, deming;
  double naive_std_error = 0.0;   // of the least-squares slope
  Eigen::VectorXd residual;       // V minus the least-squares line
  Eigen::Index block_length = 0;  // the moving-block bootstrap's, samples
  double deming_lambda = 0.0;     // var(gyro noise) / var(reference noise)
};

// V = Kc omega + b over the swing, by least squares and by Deming with the noise variances
// given (filtered, at rest); taps is the ZPLP's.
SwingLineFits fit_swing_lines(const Eigen::VectorXd& omega_swing, const Eigen::VectorXd& V_aligned,
                              const Swing& swing, Eigen::Index taps, double var_reference,
                              double var_gyro);

struct HalfSwingSignals {
  const Eigen::VectorXd& V_filtered;  // aligned: where its sign changes marks the ends
  const Eigen::VectorXd& V_raw;       // aligned: what is integrated
  const Eigen::VectorXd& angle_deg;   // unfiltered
  const Eigen::VectorXd& omega_dps;   // filtered: which half swings reach the threshold
  Eigen::Index first_sample = 0;      // half swings starting earlier are left out (clipping)
};

struct HalfSwingFit {
  std::vector<TurningPoint> ends;  // the turning points moved to the gyro's sign changes
  HalfSwings half_swings;
  Eigen::Index begin = 0, end = 0;  // half swings [begin, end) that reach the threshold
  Eigen::Index angle_half_window =
      0;  // samples of the quartic at each end (turning_point_angle_deg)
  IntegratedFit fit;
};

// The integrated form between turning points, with the gyro's zero taken at the least-
// squares intercept when locating its sign changes. Throws core::InputError for fewer than 4 half
// swings reaching min_rate_dps.
HalfSwingFit fit_half_swings(const HalfSwingSignals& signals, const PendulumFit& pendulum,
                             double zero_bias_V, double zero_intercept_V, double fs_Hz,
                             double min_rate_dps);

// The fit's half swings with each one's integral of omega^3 dt (deg^3/s^2) in place of that of
// V - ZB, over the same ends and angles. fit_integrated on them over [half.begin, half.end)
// is the integrated form's own slope of omega^3 on omega, deg^2/s^2: a cubic c bends the
// integrated Kc by c times it (the omitted-variable identity of that fit); it weighs the swing
// by its half swings' delta theta^2, not by omega^2 sample by sample as the line does, and is
// about 0.85 of the line's beta on the paper's rig.
HalfSwings half_swing_cubes(const HalfSwingFit& half, const Eigen::VectorXd& omega_dps,
                            const Eigen::VectorXd& angle_deg, double fs_Hz);

}  // namespace gyrorig::calib
