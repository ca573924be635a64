#pragma once
// The gyro's zero bias: step 5's value at rest, and how far the bias during the swing sits
// from it.
#include <Eigen/Core>

#include "gyrorig/calib/estimate.hpp"
#include "gyrorig/calib/line_fit.hpp"
#include "gyrorig/calib/zero_bias.hpp"
#include "rest_periods.hpp"

namespace gyrorig::calib {

struct ZeroBiasStep {
  ZeroBias zero_bias;
  Estimate zero_bias_V;  // the same with its 95 % interval
};

// Step 5 over the rest windows; throws core::InputError as estimate_zero_bias does.
ZeroBiasStep zero_bias_at_rest(const Eigen::VectorXd& V, const RestSamples& rest, double lsb_V);

// The paper's method takes ZB from the rest period, but what matters to Kc(t) = (V - ZB)
// / omega is the bias during the swing: any difference e(t) shifts Kc(t) by e / omega, most
// near the threshold. The bias after the rest period wanders (bias instability, rate random
// walk, g-sensitivity); the joint fit measures it: in 5 s windows of the swing,
// b_w = mean(V - Kc_LS omega). Returns their RMS distance from ZB (the least-squares
// intercept's when the swing is shorter than one window). Reported, not drawn: the
// histogram's replicates recount Kc(t) that hold the departure already (BootstrapInput). V_swing
// and omega_swing hold the swing only.
double swing_bias_shift(const Eigen::VectorXd& V_swing, const Eigen::VectorXd& omega_swing,
                        const Line& least_squares, double zero_bias_V, double fs_Hz);

}  // namespace gyrorig::calib
