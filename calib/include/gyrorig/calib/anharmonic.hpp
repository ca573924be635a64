#pragma once
// Self-calibration with no angle reference (docs/calibrate.md, "Self-calibration with no
// reference (`anharmonic`)"): a pendulum's half period grows with its amplitude,
// T(A) = 2 K(sin(A / 2)) / w0, and the gyro's own integral over a half swing reads that
// amplitude in volt-seconds, integral (V - ZB) dt = Kc * 2A. As the swing decays the pairs
// (integral, half period) trace T against A / Kc, whose curvature gives Kc and w0 with no pot.
#include <Eigen/Core>
#include <string>

namespace gyrorig::calib {

// Half swings between the gyro's own sign changes.
struct GyroHalfSwings {
  Eigen::VectorXd crossing_t_s;  // m + 1 zero crossings, linearly interpolated
  Eigen::VectorXd integral_Vs;   // m integrals of (V - zero) between consecutive crossings
  // sum |t| k(t) of the zero-phase kernel k the crossings were found through (0: none). At a
  // turning point Coulomb friction kinks the rate (its slope changes by 2 theta_f wn^2), and a
  // symmetric filter moves the zero of a kinked line late by theta_f kink_lag_s / sin A, more
  // as the swing decays: Kc +0.006 % on the paper's rig if left in the crossings.
  double kink_lag_s = 0.0;
};

// The crossings of V_filtered - zero_V within samples [begin, end) with hysteresis: a sign
// counts once the signal passes +-hysteresis_V (so noise near zero at rest or at a crossing
// makes no extra half swings), and the crossing is the last sign change before that. The
// integral is of the raw V's linear interpolant between crossings, less its curvature term
// -(f'' / 2) s (h - s) per interval (f'' from second differences): the trapezoid alone reads
// a sinusoid's half swing (w h)^2 / 12 low, 4e-5 on the paper's pendulum, and that is a
// scale error. t0_s is the time of sample 0; fs_Hz the sample rate.
GyroHalfSwings gyro_half_swings(const Eigen::Ref<const Eigen::VectorXd>& V_raw,
                                const Eigen::Ref<const Eigen::VectorXd>& V_filtered, double zero_V,
                                double hysteresis_V, double t0_s, double fs_Hz, Eigen::Index begin,
                                Eigen::Index end);

// V with the gyro's cubic bend taken off about zero_V: u = V - zero_V becomes
// u - beta u^3 + 3 beta^2 u^5, the series inverse to second order of u = k1 w + k3 w^3 with
// beta = k3 / k1^3 (1/V^2), so that a half swing's integral reads k1 * dtheta, the scale at
// zero rate, as every other method reports it. beta is the bend's shape in the gyro's own
// volts: a reference whose scale is off by (1 + e) fits k1 / (1 + e) and k3 / (1 + e)^3, and
// beta not at all, so taking it from the cubic fitted against the pot borrows none of the
// pot's slope, and the self-calibration stays a check of that slope.
Eigen::VectorXd without_output_bend(const Eigen::VectorXd& V, double zero_V, double beta_per_V2);

// The half period of an undamped pendulum of amplitude A (rad) and small-swing frequency w0:
// 2 K(sin(A / 2)) / w0, K the complete elliptic integral of the first kind.
double pendulum_half_period_s(double amplitude_rad, double omega0_rad_s);

struct AnharmonicOptions {
  Eigen::Index min_half_swings = 10;
  // Below it the period changes by less than A^2 / 16 = 0.19 % over the whole swing and a
  // 1e-4 timing error alone moves Kc by 2.6 %.
  double min_largest_amplitude_deg = 10.0;
  double max_rel_std_error = 0.05;  // above it the fit is reported absent, not as a number
  // The pivot's losses measured from the spans' decay and each modelled half period
  // lengthened by what they add to it (docs/calibrate.md, "Damping"); false: the undamped
  // period at the mean of its ends' amplitudes, which reads Kc low by about 3 zeta^2 and more.
  bool correct_losses = true;
};

struct AnharmonicFit {
  bool estimated = false;
  std::string absent_reason;  // why not, when !estimated
  double kc_V_per_dps = 0.0, kc_std_error_V_per_dps = 0.0;
  double omega0_rad_s = 0.0, omega0_std_error_rad_s = 0.0;  // damped, at zero amplitude
  double rate_offset_dps = 0.0;  // the swing's bias minus the zero used, in deg/s
  double dof = 0.0;              // crossings / tau - parameters
  double tau_crossings = 1.0;    // integrated autocorrelation time of the residuals
  double residual_rms_s = 0.0;
  Eigen::Index half_swings = 0;
  double amplitude_min_deg = 0.0, amplitude_max_deg = 0.0;  // fitted, (min, max) of |dtheta| / 2
  // The bend taken off the output first (without_output_bend; calibrate does it when the scale
  // is reported at zero rate). kc_* above are then the corrected fit's, its std error the
  // fit's own; the bend's share is bend_rel_std, |bend_shift_rel| times beta's relative
  // uncertainty (c's noise and the pot's shape, calibrate.cpp), since the shift is linear in
  // beta to the order it is taken.
  bool bend_corrected = false;
  double bend_beta_per_V2 = 0.0;
  double bend_shift_rel = 0.0;  // Kc with the bend off / Kc with it on - 1
  double bend_rel_std = 0.0;
  // The losses' correction (correct_losses): the viscous ratio, Coulomb angle and quadratic
  // drag fitted to the spans' decay (fit_swing_losses) with their standard errors, and what
  // they moved Kc by. kc_std_error_V_per_dps holds their share, losses_rel_std, in
  // quadrature: the losses' covariance through the refit's linearised sensitivity.
  bool losses_corrected = false;
  std::string losses_absent_reason;  // why not, when correct_losses asked and !losses_corrected
  double loss_zeta = 0.0, loss_zeta_std_error = 0.0;
  double loss_coulomb_deg = 0.0, loss_coulomb_std_error_deg = 0.0;
  double loss_drag_per_rad = 0.0, loss_drag_std_error_per_rad = 0.0;
  double losses_shift_rel = 0.0;  // Kc corrected / Kc with the undamped periods - 1
  double losses_rel_std = 0.0;
};

// Fits the crossing times t_j = t_0 + sum_{k<j} T_k + c_j with T_k the half period at the
// half swing's amplitude A_k = s_k (I_k / Kc - b T_k) / 2 (s_k its sign, b the rate offset)
// and c_j = +-b / (w0^2 sin A_j), crossing j's shift from its turning point (V - zero crosses
// where the rate is -b). Parameters t_0, Kc, w0 and b by Gauss-Newton. Fitting the crossing times,
// not the half periods, keeps the timing errors white (a half period's two ends are shared with its
// neighbours). The covariance is the fit's, scaled by the residual variance and its autocorrelation
// time. With correct_losses the losses come from the first fit's spans and a second fit has T_k (1
// + delta(A_k)). Never throws on data: a swing it cannot estimate comes back !estimated with the
// reason.
AnharmonicFit fit_anharmonic(const GyroHalfSwings& half_swings, const AnharmonicOptions& options);

}  // namespace gyrorig::calib
