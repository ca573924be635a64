#pragma once
// The pivot's losses as the anharmonic self-calibration needs them (docs/calibrate.md,
// "Damping"): a decaying half swing is not the undamped one at the mean of its ends'
// amplitudes. Viscous damping (zeta) lengthens it by zeta^2 A^2 (81 - pi^2) / 192 at small A,
// and Coulomb friction and air drag, harmless alone (an undamped swing is time-reversible),
// add terms first order in each times zeta. Both are measured from the gyro's own spans'
// decay, so the correction borrows nothing from a reference.
#include <Eigen/Core>

namespace gyrorig::calib {

// In the pendulum's own time (tau = wn t): theta'' + sin(theta) = -2 zeta theta'
// - theta_f sign(theta') - c_q theta' |theta'|.
struct SwingLosses {
  bool estimated = false;
  double zeta = 0.0;          // viscous damping ratio
  double coulomb_rad = 0.0;   // theta_f: Coulomb torque / (I wn^2)
  double drag_per_rad = 0.0;  // c_q: quadratic drag torque / (I theta'^2)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (zeta, theta_f, c_q)
  double residual_rms_rad = 0.0;
};

// The three losses by linear least squares on the drop over each two half swings,
// D_k = d_k - d_{k+1} (= A_k - A_{k+2}) at m_k = (d_k + d_{k+1}) / 4 (= A_{k+1}), from the
// spans d_k (rad, positive, in order): D = 2 pi zeta m (1 + 0.1144 m^2 + 0.0123 m^4)
// + theta_f 4 m / sin m + c_q 8 (sin m - m cos m) / sin m (the last two from a half swing's
// energy balance, to first order in the loss: the drop linearised, the drag's work taken on
// the undamped path; the first's 0.1144 is 11/96 to its fit). Signed, not clipped
// at zero: a clip biases the correction (+0.12 zeta^2 on viscous losses alone). The
// covariance is the residuals' variance times their autocorrelation time; D_k shares d_{k+1}
// with its neighbour (a -1/2 lag-1 correlation, which telescopes), so that time would fall
// below 1 and is taken as 1: on the paper rig's 86 half swings the standard errors are 3-4.5
// times the estimates' spread, harmless while their share of Kc's variance is under 1 %.
// Not estimated (estimated false) with fewer than 6 drops, a swing past 90 deg, rank < 3 or
// a covariance that is not one.
SwingLosses fit_swing_losses(const Eigen::Ref<const Eigen::VectorXd>& span_rad);

// delta(A): a damped half swing's period over the undamped T(A) at its mean amplitude A
// (rad), less 1. Derived: beta = (81 - pi^2) / 192 and X0 = 16 / (9 pi); the rest fitted to
// single half swings integrated numerically for zeta -> 0 and A up to 45 deg (assumed: the
// series beyond their range).
double half_period_loss_factor(double amplitude_rad, const Eigen::Vector3d& zeta_coulomb_drag);

}  // namespace gyrorig::calib
