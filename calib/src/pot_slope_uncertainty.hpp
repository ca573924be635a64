#pragma once
// The pot slope each method effectively uses, and its relative uncertainty: every Kc scales
// with it, and each method weights the local slope along the swing differently.
#include <Eigen/Core>
#include <vector>

#include "gyrorig/calib/pot_static.hpp"
#include "scale_methods.hpp"
#include "swing_detection.hpp"

namespace gyrorig::calib {

struct PotSlopeUncertainty {
  double pointwise = 0.0;    // the histogram: every sample above the threshold alike
  double swing = 0.0;        // least squares and Deming: the local slope weighted by omega^2
  double half_swings = 0.0;  // the integrated form: secants between turning points, by dtheta^2
};

// d(effective slope)/d(coefficients) for the mean local slope p'(theta) over samples with
// weights w: g_k = k E_w[theta^(k-1)].
Eigen::VectorXd local_slope_gradient(const PotFit& pot, const std::vector<double>& theta,
                                     const std::vector<double>& w);

// d(effective slope)/d(coefficients) for the mean secant slope over the half swings
// [begin, end) between the ends' samples, weighted by dtheta^2.
Eigen::VectorXd secant_slope_gradient(const PotFit& pot, const Eigen::VectorXd& angle_deg,
                                      const HalfSwingFit& half);

// From the static fit's coefficient covariance; a pot given without a table has only
// `given_rel_std`, the same for every method.
PotSlopeUncertainty pot_slope_uncertainty(const PotFit& pot, const Eigen::VectorXd& angle_deg,
                                          const Eigen::VectorXd& omega_dps, const Swing& swing,
                                          const std::vector<Eigen::Index>& pointwise_index,
                                          const HalfSwingFit& half, double given_rel_std);

}  // namespace gyrorig::calib
