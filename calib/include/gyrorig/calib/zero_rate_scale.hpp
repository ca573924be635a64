#pragma once
// The scale factor at zero rate under a cubic nonlinearity. A gyro's output bends as
// V = Kc omega + c omega^3 + ZB (the datasheet's "nonlinearity, % of full scale"), and a
// straight line through a swing reaching 150 deg/s has the slope Kc + c beta, beta the
// regression slope of omega^3 on omega over the swing: 0.1 % off the IDG-500's Kc at its
// datasheet's 1 % of full scale, more than the fit's own noise. Fitting the cubic beside
// the line gives Kc at zero rate; the difference, with its standard error, corrects every
// method's Kc (their weights over the swing differ a little, so the correction is the least-
// squares line's for all of them).
#include <Eigen/Core>

#include "gyrorig/calib/scale_correction.hpp"

namespace gyrorig::calib {

struct ZeroRateScale {
  double cubic_V_per_dps3 = 0.0;  // c, from V = Kc omega + c omega^3 + b over the swing
  double cubic_t_value = 0.0;     // c / its standard error (Newey-West)
  double slope_shift_pct = 0.0;   // (line's slope - Kc at zero rate) / line's slope, %
  ScaleCorrection correction;     // Kc at zero rate = the line's Kc * factor
};

// `slope_V_per_dps` is the straight line's over the same samples; hac_lags the residual's
// correlation length in samples (the bootstrap's block length). Needs at least 10 samples
// and rates that vary.
ZeroRateScale zero_rate_scale(const Eigen::VectorXd& omega_dps, const Eigen::VectorXd& V,
                              double slope_V_per_dps, Eigen::Index hac_lags);

}  // namespace gyrorig::calib
