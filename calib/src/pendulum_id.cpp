#include "gyrorig/calib/pendulum_id.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <string>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/second_order.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {
namespace {

// Slope and intercept of y on x by least squares.
std::pair<double, double> line_fit(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  const double mx = x.mean(), my = y.mean();
  const double sxx = (x.array() - mx).square().sum();
  const double slope = ((x.array() - mx) * (y.array() - my)).sum() / sxx;
  return {slope, my - slope * mx};
}

}  // namespace

std::vector<TurningPoint> find_turning_points(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                                              const Eigen::Ref<const Eigen::VectorXd>& angle_deg,
                                              const Eigen::Ref<const Eigen::VectorXd>& omega_dps,
                                              Eigen::Index begin, Eigen::Index end,
                                              double min_swing_deg) {
  std::vector<TurningPoint> out;
  std::vector<bool> is_max;
  const Eigen::Index n = angle_deg.size();
  begin = std::max<Eigen::Index>(begin, 1);
  end = std::min(end, n - 1);
  for (Eigen::Index i = begin; i < end; ++i) {
    const double w0 = omega_dps(i - 1), w1 = omega_dps(i);
    if (!((w0 > 0.0 && w1 <= 0.0) || (w0 < 0.0 && w1 >= 0.0))) continue;
    const bool maximum = w0 > 0.0;
    // The extreme sample of the two around the sign change, then a parabola through it and
    // its neighbours for the sub-sample time and angle.
    Eigen::Index k =
        (maximum ? angle_deg(i) > angle_deg(i - 1) : angle_deg(i) < angle_deg(i - 1)) ? i : i - 1;
    k = std::clamp<Eigen::Index>(k, 1, n - 2);
    const double am = angle_deg(k - 1), a0 = angle_deg(k), ap = angle_deg(k + 1);
    const double curv = am - 2.0 * a0 + ap;
    double delta = curv != 0.0 ? 0.5 * (am - ap) / curv : 0.0;
    delta = std::clamp(delta, -1.0, 1.0);
    TurningPoint tp;
    tp.index = k;
    tp.angle_deg = a0 - 0.25 * (am - ap) * delta;
    const double dt = delta >= 0.0 ? t_s(k + 1) - t_s(k) : t_s(k) - t_s(k - 1);
    tp.t_s = t_s(k) + delta * dt;
    if (!out.empty() && is_max.back() == maximum) {
      // Same kind twice (noise split a turning point): keep the more extreme.
      if (maximum ? tp.angle_deg > out.back().angle_deg : tp.angle_deg < out.back().angle_deg) {
        out.back() = tp;
      }
      continue;
    }
    if (!out.empty() && std::abs(tp.angle_deg - out.back().angle_deg) < min_swing_deg) continue;
    out.push_back(tp);
    is_max.push_back(maximum);
  }
  return out;
}

PendulumId identify_pendulum(const std::vector<TurningPoint>& tps) {
  const auto n = static_cast<Eigen::Index>(tps.size());
  if (n < 4) {
    throw core::InputError(
        "only " + std::to_string(n) +
        " turning points in the swing: at least 4 (two periods) are needed to "
        "identify the pendulum; release it from a larger angle or record longer");
  }
  const Eigen::Index m = n - 1;  // peak-to-peak amplitudes
  Eigen::VectorXd k(m), lnP(m), kt(n), t(n);
  for (Eigen::Index i = 0; i < m; ++i) {
    k(i) = static_cast<double>(i);
    const double P = std::abs(tps[static_cast<std::size_t>(i + 1)].angle_deg -
                              tps[static_cast<std::size_t>(i)].angle_deg);
    if (!(P > 0.0)) throw core::InputError("two successive turning points at the same angle");
    lnP(i) = std::log(P);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    kt(i) = static_cast<double>(i);
    t(i) = tps[static_cast<std::size_t>(i)].t_s;
  }
  PendulumId id;
  id.n_peaks = n;
  const auto [s_lnP, c_lnP] = line_fit(k, lnP);
  (void)c_lnP;
  id.log_decrement = -2.0 * s_lnP;  // two half swings per period
  const double two_pi = 2.0 * core::kPi;
  id.zeta = id.log_decrement / std::sqrt(two_pi * two_pi + id.log_decrement * id.log_decrement);
  id.damped_period_s = 2.0 * line_fit(kt, t).first;
  id.omega_n_rad_s = two_pi / (id.damped_period_s * std::sqrt(1.0 - id.zeta * id.zeta));
  for (Eigen::Index i = 0; i + 2 < m; i += 2) {
    const double d = lnP(i) - lnP(i + 2);
    id.zeta_per_cycle.push_back(d / std::sqrt(two_pi * two_pi + d * d));
  }
  // Centre of the swing: a_k = c + A (-1)^k r^k with r known is linear in (c, A).
  const double r = std::exp(s_lnP);
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd a(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A(i, 0) = 1.0;
    A(i, 1) = (i % 2 == 0 ? 1.0 : -1.0) * std::pow(r, static_cast<double>(i));
    a(i) = tps[static_cast<std::size_t>(i)].angle_deg;
  }
  id.equilibrium_deg = A.colPivHouseholderQr().solve(a)(0);
  return id;
}

Eigen::VectorXd second_order_response(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                                      double t_release_s, double theta0_deg, double theta_eq_deg,
                                      double zeta, double omega_n_rad_s) {
  if (!(zeta >= 0.0 && zeta < 1.0) || !(omega_n_rad_s > 0.0)) {
    throw core::InputError("the second-order model needs 0 <= zeta < 1 and wn > 0");
  }
  // The model is linear, so core's closed form runs in degrees as well as in radians.
  const core::SecondOrderModel model(omega_n_rad_s, zeta, theta0_deg, theta_eq_deg);
  Eigen::VectorXd out(t_s.size());
  for (Eigen::Index i = 0; i < t_s.size(); ++i) {
    const double tau = t_s(i) - t_release_s;
    out(i) = tau <= 0.0 ? theta0_deg : model.theta_rad(tau);
  }
  return out;
}

}  // namespace gyrorig::calib
