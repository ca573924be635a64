#include "swing_losses.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "gyrorig/calib/stats.hpp"

namespace gyrorig::calib {

using Eigen::Index;

namespace {

constexpr double kPi = 3.14159265358979323846;

// delta's coefficients. The series in A are those of single half swings integrated to
// rtol 1e-13 and fitted for zeta from 0.001 to 0.004 (their zeta^3 dependence is 0.1 %).
constexpr double kBeta = (81.0 - kPi * kPi) / 192.0;  // derived: zeta^2 A^2
constexpr double kGamma = 0.1133, kEta = 0.0299;      // fitted: zeta^2 A^4, A^6
constexpr double kX0 = 16.0 / (9.0 * kPi);            // derived: zeta theta_f A, zeta c_q A
constexpr double kX1 = 0.2152, kX2 = 0.0625;          // fitted: Coulomb x viscous
constexpr double kZ1 = 0.2529, kZ2 = 0.0915;          // fitted: drag x viscous
constexpr double kQ0 = 1.0 / 6.0, kQ1 = 0.0401, kQ2 = 0.0143;  // fitted: drag alone
constexpr double kF0 = 0.2005, kF1 = 0.0967;                   // fitted: Coulomb x drag
constexpr double kC2 = 0.1028, kC4 = 0.0317;                   // fitted: Coulomb alone
// The viscous decay's amplitude dependence, ln(A1 / A0) = -pi zeta (1 + 11 A^2 / 96 + ...):
constexpr double kD1 = 0.1144, kD2 = 0.0123;  // fitted (11 / 96 = 0.11458 derived)

}  // namespace

double half_period_loss_factor(double a, const Eigen::Vector3d& l) {
  const double z = l(0), f = l(1), q = l(2), a2 = a * a;
  return z * z * a2 * (kBeta + a2 * (kGamma + a2 * kEta)) +
         z * f * a * (kX0 + a2 * (kX1 + a2 * kX2)) + z * q * a * (kX0 + a2 * (kZ1 + a2 * kZ2)) +
         q * q * a2 * (kQ0 + a2 * (kQ1 + a2 * kQ2)) + f * q * a2 * (kF0 + a2 * kF1) +
         f * f * a2 * (kC2 + a2 * kC4);
}

SwingLosses fit_swing_losses(const Eigen::Ref<const Eigen::VectorXd>& d) {
  SwingLosses out;
  const Index n = d.size() - 1;
  if (n < 6 || !d.allFinite()) return out;
  Eigen::MatrixXd X(n, 3);
  Eigen::VectorXd D(n);
  for (Index k = 0; k < n; ++k) {
    const double m = 0.25 * (d(k) + d(k + 1)), m2 = m * m, s = std::sin(m);
    if (!(m > 0.0 && m < 0.5 * kPi)) return out;
    D(k) = d(k) - d(k + 1);
    X(k, 0) = 2.0 * kPi * m * (1.0 + m2 * (kD1 + m2 * kD2));
    X(k, 1) = 4.0 * m / s;
    X(k, 2) = 8.0 * (s - m * std::cos(m)) / s;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < 3) return out;
  const Eigen::Vector3d c = qr.solve(D);
  const Eigen::VectorXd r = D - X * c;
  const double tau = integrated_autocorrelation_time(r, n / 4);
  const double sigma2 = r.squaredNorm() / static_cast<double>(n - 3);
  out.covariance = (X.transpose() * X).inverse() * sigma2 * tau;
  out.zeta = c(0);
  out.coulomb_rad = c(1);
  out.drag_per_rad = c(2);
  out.residual_rms_rad = std::sqrt(r.squaredNorm() / static_cast<double>(n));
  // An ill-conditioned X'X can invert to a negative variance: no estimate then, rather than a
  // NaN standard error.
  out.estimated =
      c.allFinite() && out.covariance.allFinite() && out.covariance.diagonal().minCoeff() >= 0.0;
  return out;
}

}  // namespace gyrorig::calib
