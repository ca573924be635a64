#include "swing_losses.hpp"

#include <gtest/gtest.h>

#include <boost/math/special_functions/ellint_1.hpp>
#include <cmath>
#include <vector>

#include "support/rk4.hpp"

namespace gyrorig::calib {
namespace {

constexpr double kPi = 3.14159265358979323846;

// theta'' = -sin(theta) - 2 zeta theta' - theta_f sign(theta') - c_q theta' |theta'| in the
// pendulum's own time, by RK4 at h = 2e-3; each turning point (theta' = 0) is then found by
// Newton steps of RK4 sub-steps, to rounding. Returns the turning times and angles.
struct Turns {
  std::vector<double> t, theta;
};

Turns swing(double theta0, double zeta, double theta_f, double c_q, int half_swings) {
  const auto acc = [&](double th, double om) {
    const double s = om > 0.0 ? 1.0 : (om < 0.0 ? -1.0 : (th > 0.0 ? -1.0 : 1.0));
    return -std::sin(th) - 2.0 * zeta * om - theta_f * s - c_q * om * std::abs(om);
  };
  const auto rk4 = [&](double& th, double& om, double h) { testing::rk4_step(th, om, h, acc); };

  Turns out{{0.0}, {theta0}};
  double th = theta0, om = 0.0, t = 0.0;
  const double h = 2e-3;
  while (static_cast<int>(out.t.size()) <= half_swings) {
    double th1 = th, om1 = om;
    rk4(th1, om1, h);
    if (om != 0.0 && (om1 > 0.0) != (om > 0.0)) {
      double dt = 0.0;
      for (int i = 0; i < 4; ++i) {  // Newton on theta'(dt) from the step's start
        double a = th, b = om;
        rk4(a, b, dt);
        dt -= b / acc(a, b);
      }
      double a = th, b = om;
      rk4(a, b, dt);
      out.t.push_back(t + dt);
      out.theta.push_back(a);
    }
    th = th1;
    om = om1;
    t += h;
  }
  return out;
}

Eigen::VectorXd spans(const Turns& s) {
  Eigen::VectorXd d(static_cast<Eigen::Index>(s.theta.size()) - 1);
  for (Eigen::Index k = 0; k < d.size(); ++k) {
    d(k) =
        std::abs(s.theta[static_cast<std::size_t>(k + 1)] - s.theta[static_cast<std::size_t>(k)]);
  }
  return d;
}

TEST(SwingLosses, TheThreeLossesComeBackFromTheSpansOfASwing) {
  // The paper rig's losses (zeta 0.0088, theta_f 0.0192 deg, c_q 1.53e-3) from 40 deg down to
  // about 4 deg. The drop model's own error is the viscous drop's A^6 term and the losses'
  // cross terms in the decay, of order zeta theta_f: well under 1 % of each.
  const double zeta = 0.0088, theta_f = 0.0192 * kPi / 180.0, c_q = 1.53e-3;
  const SwingLosses l = fit_swing_losses(spans(swing(40.0 * kPi / 180.0, zeta, theta_f, c_q, 70)));
  ASSERT_TRUE(l.estimated);
  EXPECT_NEAR(l.zeta / zeta, 1.0, 2e-3);
  EXPECT_NEAR(l.coulomb_rad / theta_f, 1.0, 1e-2);
  EXPECT_NEAR(l.drag_per_rad / c_q, 1.0, 1e-2);
  // Noise-free: the covariance is the model's misfit, far below the values.
  EXPECT_LT(std::sqrt(l.covariance(0, 0)), 1e-3 * zeta);
  // Too few spans, or one past 180 deg: nothing estimated.
  EXPECT_FALSE(fit_swing_losses(Eigen::VectorXd::Constant(6, 0.5)).estimated);
  Eigen::VectorXd wild = Eigen::VectorXd::LinSpaced(20, 0.5, 0.4);
  wild(3) = 7.0;
  EXPECT_FALSE(fit_swing_losses(wild).estimated);
}

// A half swing's period over the undamped one at its mean amplitude (the mean of its ends,
// returned in *mean_rad), in the pendulum's time: 2 K(sin(A / 2)) / sqrt(1 - zeta^2), the
// damped small-swing frequency.
double measured_delta(double theta0, double zeta, double theta_f, double c_q, double* mean_rad) {
  const Turns s = swing(theta0, zeta, theta_f, c_q, 1);
  *mean_rad = 0.5 * (std::abs(s.theta[0]) + std::abs(s.theta[1]));
  const double undamped =
      2.0 * boost::math::ellint_1(std::sin(0.5 * *mean_rad)) / std::sqrt(1.0 - zeta * zeta);
  return (s.t[1] - s.t[0]) / undamped - 1.0;
}

// delta from a 30 deg release less delta from a 1 deg one, from the swing and from the
// formula at each's mean amplitude: a part of delta the same at every amplitude (Coulomb
// alone has theta_f^2 / 4) only moves w0, which the fit has free, so only differences count.
void expect_delta_difference(double zeta, double theta_f, double c_q, double tolerance) {
  const Eigen::Vector3d l(zeta, theta_f, c_q);
  double a = 0.0, small = 0.0;
  const double big_delta = measured_delta(30.0 * kPi / 180.0, zeta, theta_f, c_q, &a);
  const double measured = big_delta - measured_delta(kPi / 180.0, zeta, theta_f, c_q, &small);
  const double expected = half_period_loss_factor(a, l) - half_period_loss_factor(small, l);
  EXPECT_NEAR(measured / expected, 1.0, tolerance) << zeta << " " << theta_f << " " << c_q;
}

TEST(SwingLosses, TheHalfPeriodFactorIsADampedHalfSwings) {
  // Viscous alone at 30 deg: delta = zeta^2 A^2 (0.3705 + 0.1133 A^2 + ...), 2.5e-5 at
  // zeta = 0.015. The coefficients were fitted for zeta -> 0, so the next order, zeta^4 A^2,
  // is some zeta^2 = 2e-4 of it; 1 % bounds that and the fitted digits.
  expect_delta_difference(0.005, 0.0, 0.0, 1e-2);
  expect_delta_difference(0.015, 0.0, 0.0, 1e-2);
  // At small amplitude the derived (81 - pi^2) / 192 alone.
  const double small = 5.0 * kPi / 180.0;
  EXPECT_NEAR(half_period_loss_factor(small, {0.01, 0.0, 0.0}) / (1e-4 * small * small),
              (81.0 - kPi * kPi) / 192.0, 2e-3);
  // Coulomb and drag each with viscous damping: first order in each (X0 = 16 / (9 pi) at
  // small A), as the swing shows, to 2 % (their fitted A^2 and A^4 coefficients).
  expect_delta_difference(0.01, 1e-3, 0.0, 2e-2);
  expect_delta_difference(0.01, 0.0, 5e-3, 2e-2);
  // Without viscous damping a swing is time-reversible: Coulomb and drag alone leave almost
  // nothing (the even theta_f^2 and c_q^2 terms).
  EXPECT_LT(std::abs(half_period_loss_factor(30.0 * kPi / 180.0, {0.0, 1e-3, 0.0})), 1e-6);
}

}  // namespace
}  // namespace gyrorig::calib
