#pragma once
// Step 8: the paper's pendulum identification (Ogata): the damping ratio and natural
// frequency from the logarithmic decrement of successive peaks and their spacing, and the
// paper's second-order model theta'' + 2 zeta wn theta' + wn^2 theta = 0 simulated with them.
#include <Eigen/Core>
#include <vector>

namespace gyrorig::calib {

struct TurningPoint {
  Eigen::Index index = 0;  // nearest sample
  double t_s = 0.0;        // refined by a parabola through three samples
  double angle_deg = 0.0;
};

// The turning points (omega changes sign) of the swing in samples [begin, end), on the
// filtered angle and speed. A sign change counts only once the angle has moved by
// min_swing_deg since the last turning point, so noise near a turning point does not split it.
// Turning points alternate (a maximum, then a minimum...); of two of the same kind in a row
// the more extreme is kept.
std::vector<TurningPoint> find_turning_points(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                                              const Eigen::Ref<const Eigen::VectorXd>& angle_deg,
                                              const Eigen::Ref<const Eigen::VectorXd>& omega_dps,
                                              Eigen::Index begin, Eigen::Index end,
                                              double min_swing_deg);

struct PendulumId {
  double zeta = 0.0;
  double omega_n_rad_s = 0.0;
  double damped_period_s = 0.0;
  double log_decrement = 0.0;          // per full period
  double equilibrium_deg = 0.0;        // centre of the swing
  Eigen::Index n_peaks = 0;            // turning points used
  std::vector<double> zeta_per_cycle;  // Ogata's ln(x_k / x_k+1) one period apart, per cycle
  double model_rms_error_deg = 0.0;    // paper's model vs measured angle over the swing
  double model_rms_error_first_10s_deg = 0.0;
};

// Uses the peak-to-peak amplitudes P_k = |a_k+1 - a_k| of successive turning points, which
// do not depend on the equilibrium: P_k = P_0 r^k with r = exp(-delta / 2). ln P_k and t_k are
// fitted against k by least squares; zeta = delta / sqrt(4 pi^2 + delta^2),
// wn = 2 pi / (Td sqrt(1 - zeta^2)). Throws core::InputError with fewer than 4 turning points.
PendulumId identify_pendulum(const std::vector<TurningPoint>& turning_points);

// The paper's model released at t_release_s from theta0 (omega = 0), settling to theta_eq.
// theta(t) = theta0 for t < t_release_s.
Eigen::VectorXd second_order_response(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                                      double t_release_s, double theta0_deg, double theta_eq_deg,
                                      double zeta, double omega_n_rad_s);

}  // namespace gyrorig::calib
