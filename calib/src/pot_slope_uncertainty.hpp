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

// sum_i w_i d p'(theta_i) / d(coefficients): g_k = k sum_i w_i theta_i^(k-1).
Eigen::VectorXd weighted_slope_gradient(const PotFit& pot, const std::vector<double>& theta,
                                        const std::vector<double>& w);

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

// Corrected to zero rate (zero_rate_scale.hpp), each method's Kc also moves with the cubic c
// fitted beside the line, and the pot's error reaches c too: a relative error e(theta) of the
// rate reference moves the linear and the cubic coefficient of V = a + b u + C u^3
// (u = omega / peak) by b sum wb_i e_i and b sum wc_i e_i, with wb_i = u_i hb_i and
// wc_i = u_i hc_i from the fit's hat-matrix rows hb, hc. So least squares and Deming carry
// the gradient of sum wb p' (the line's omega^2 weights overstate the pot's share: 0.23 % for
// a spread of 0.185 % on the paper's IDG-300 rig, 100 of 100 covered), the integrated form its
// secants' less beta_int / peak^2 times that of sum wc p', the histogram its pointwise one less
// mean_w2 / peak^2 times it (beta_int: the half swings' regression of omega^3 on omega;
// mean_w2: the mean omega^2 of the modal bin's samples; both deg^2/s^2).
struct ZeroRateWeights {
  double beta_integrated_dps2 = 0.0, histogram_mean_w2_dps2 = 0.0;
};
PotSlopeUncertainty zero_rate_pot_slope_uncertainty(
    const PotFit& pot, const Eigen::VectorXd& angle_deg, const Eigen::VectorXd& omega_dps,
    const Swing& swing, const std::vector<Eigen::Index>& pointwise_index, const HalfSwingFit& half,
    double given_rel_std, const ZeroRateWeights& z);

// The relative standard uncertainty the pot's static fit leaves on the bend's shape
// beta = k3 / k1^3 = C / b^3 (anharmonic.hpp's without_output_bend), C / b being
// cubic_over_linear_per_dps2 * peak^2 in the cubic's u = omega / peak. A relative rate error
// e_i = -dp'(theta_i) / p'(theta_i) moves b and C by the fit's hat rows hb, hc applied to
// -(b u e + 3 C u^3 e), so d beta / beta = sum W_i e_i with
// W = -(b / C) hc u - 3 hc u^3 + 3 hb u + 9 (C / b) hb u^3. A uniform e (the pot's slope) gives
// exactly 0: sum hc u = 0, sum hc u^3 = 1, sum hb u = 1, sum hb u^3 = 0. Its shape does not:
// b / C is some 500 on the paper's rig, so the protractor's errors, fixed within a trial,
// reach beta through the first term, a share the cubic's Newey-West error cannot see. 0 for a
// pot given as a line (no shape).
double pot_bend_shape_rel_std(const PotFit& pot, const Eigen::VectorXd& angle_deg,
                              const Eigen::VectorXd& omega_dps, const Swing& swing,
                              double cubic_over_linear_per_dps2);

}  // namespace gyrorig::calib
