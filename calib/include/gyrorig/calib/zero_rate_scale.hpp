#pragma once
// The scale factor at zero rate under a cubic nonlinearity. A gyro's output bends as
// V = Kc omega + c omega^3 + ZB (the datasheet's "nonlinearity, % of full scale"), and a
// straight line through a swing reaching 150 deg/s has the slope Kc + c beta, beta the
// regression slope of omega^3 on omega over the swing: 0.1 % off the IDG-500's Kc at its
// datasheet's 1 % of full scale, more than the fit's own noise. Fitting the cubic beside
// the line gives Kc at zero rate. Each method weighs the swing its own way, so each is
// corrected by c times its own slope of omega^3 on omega (bend_correction): the line's beta
// for least squares and Deming, the half swings' for the integrated form (0.02 % less on
// the paper's rig than the line's, which over-corrected it), while the histogram's pointwise
// Kc(t) has c omega(t)^2 taken off sample by sample (calibrate.cpp).
#include <Eigen/Core>

#include "gyrorig/calib/scale_correction.hpp"

namespace gyrorig::calib {

struct ZeroRateScale {
  double cubic_V_per_dps3 = 0.0;  // c, from V = Kc omega + c omega^3 + b over the swing
  double cubic_t_value = 0.0;     // c / its standard error (Newey-West)
  double cubic_std_error_V_per_dps3 = 0.0;
  // The fit's own numbers, in u = omega / peak (every correction is computed from these).
  double peak_rate_dps = 0.0, cubic_u_V = 0.0, cubic_u_std_error_V = 0.0;
  double beta_u = 0.0;  // the line's slope of u^3 on u over the swing
  double slope_shift_pct = 0.0;  // (line's slope - Kc at zero rate) / line's slope, %
  ScaleCorrection correction;    // Kc at zero rate = the line's Kc * factor
};

// The correction of an estimator whose Kc (slope_V_per_dps) a cubic c shifts by c beta_dps2,
// beta_dps2 the estimator's own regression coefficient of omega^3 on omega (deg^2/s^2):
// factor 1 - c beta / Kc, its uncertainty |beta| se(c) / |Kc| (the omitted-variable identity).
ScaleCorrection bend_correction(const ZeroRateScale& z, double beta_dps2, double slope_V_per_dps);

// V - c omega^3 sample by sample: the pointwise Kc(t) = (V - ZB) / omega of a bent gyro is
// Kc + c omega(t)^2, and the histogram's mode sits where the decaying swing spends its time,
// at low rates (c times about 0.06 of the line's beta on the paper's rig), so no single
// factor from the line serves it.
Eigen::VectorXd without_bend(const Eigen::VectorXd& V, const Eigen::VectorXd& omega_dps,
                             const ZeroRateScale& z);

// `slope_V_per_dps` is the straight line's over the same samples; hac_lags the residual's
// correlation length in samples (the bootstrap's block length). Needs at least 10 samples
// and rates that vary.
ZeroRateScale zero_rate_scale(const Eigen::VectorXd& omega_dps, const Eigen::VectorXd& V,
                              double slope_V_per_dps, Eigen::Index hac_lags);

}  // namespace gyrorig::calib
