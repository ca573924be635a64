#include "swing_losses.hpp"

#include <gtest/gtest.h>

#include <boost/math/special_functions/ellint_1.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "support/rk4.hpp"

namespace gyrorig::calib {
namespace {

constexpr double kPi = 3.14159265358979323846;

// theta'' = -sin(theta) - 2 zeta theta' - theta_f sign(theta') - c_q theta' |theta'| in the
// pendulum's own time, by RK4 at h = 2e-3; each turning point (theta' = 0) is then found by
// Newton steps of RK4 sub-steps, to rounding. The sub-steps keep the sign of the motion
// before the turning point: their last stage lands on theta' = 0, and a Coulomb sign taken
// from it would kink the step (a time error 2 theta_f h / 6 over the slope, 3e-5 on a 1 deg
// swing), and the swing goes on from each turning point, so no step straddles a kink.
// Returns the turning times and angles.
struct Turns {
  std::vector<double> t, theta;
};

Turns swing(double theta0, double zeta, double theta_f, double c_q, int half_swings) {
  const auto acc_moving = [&](double th, double om, double s) {
    return -std::sin(th) - 2.0 * zeta * om - theta_f * s - c_q * om * std::abs(om);
  };
  const auto acc = [&](double th, double om) {
    return acc_moving(th, om, om > 0.0 ? 1.0 : (om < 0.0 ? -1.0 : (th > 0.0 ? -1.0 : 1.0)));
  };
  const auto rk4 = [&](double& th, double& om, double h) { testing::rk4_step(th, om, h, acc); };

  Turns out{{0.0}, {theta0}};
  double th = theta0, om = 0.0, t = 0.0;
  const double h = 2e-3;
  while (static_cast<int>(out.t.size()) <= half_swings) {
    double th1 = th, om1 = om;
    rk4(th1, om1, h);
    if (om != 0.0 && (om1 > 0.0) != (om > 0.0)) {
      const double sign = om > 0.0 ? 1.0 : -1.0;
      const auto before = [&](double x, double v) { return acc_moving(x, v, sign); };
      double dt = 0.0;
      for (int i = 0; i < 8; ++i) {  // Newton on theta'(dt) from the step's start
        double a = th, b = om;
        testing::rk4_step(a, b, dt, before);
        dt -= b / before(a, b);
      }
      double a = th, b = om;
      testing::rk4_step(a, b, dt, before);
      out.t.push_back(t + dt);
      out.theta.push_back(a);
      // On from the turning point itself, so that no step straddles the kink.
      th = a;
      om = 0.0;
      t += dt;
      continue;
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
  // Too few spans (6 drops needed), or a mean amplitude m_k = (d_k + d_{k+1}) / 4 at 90 deg or
  // past it, where the columns' 1 / sin m turns: nothing estimated.
  EXPECT_FALSE(fit_swing_losses(spans(swing(0.7, zeta, theta_f, c_q, 6))).estimated);
  EXPECT_TRUE(fit_swing_losses(spans(swing(0.7, zeta, theta_f, c_q, 8))).estimated);
  Eigen::VectorXd wild = spans(swing(0.7, zeta, theta_f, c_q, 20));
  wild(3) = wild(4) = kPi + 0.02;
  EXPECT_FALSE(fit_swing_losses(wild).estimated);
  wild(3) = wild(4) = kPi - 0.02;
  EXPECT_TRUE(fit_swing_losses(wild).estimated);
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

// delta from a release at big_deg less delta from one at 1 deg, measured on the swing and
// from the formula at each's mean amplitude: a part of delta the same at every amplitude
// (Coulomb alone has theta_f^2 / 4) only moves w0, which the fit has free, so only
// differences count. Returns (measured, formula).
std::pair<double, double> delta_difference(double big_deg, const Eigen::Vector3d& l) {
  double a = 0.0, small = 0.0;
  const double big = measured_delta(big_deg * kPi / 180.0, l(0), l(1), l(2), &a);
  const double measured = big - measured_delta(kPi / 180.0, l(0), l(1), l(2), &small);
  return {measured, half_period_loss_factor(a, l) - half_period_loss_factor(small, l)};
}

void expect_ratio_near_1(const std::pair<double, double>& d, double tolerance) {
  EXPECT_NEAR(d.first / d.second, 1.0, tolerance) << d.first << " " << d.second;
}

TEST(SwingLosses, TheHalfPeriodFactorIsADampedHalfSwings) {
  // Viscous alone at 30 deg: delta = zeta^2 A^2 (0.3705 + 0.1133 A^2 + ...), 2.5e-5 at
  // zeta = 0.015. The coefficients were fitted for zeta -> 0, so the next order, zeta^4 A^2,
  // is some zeta^2 = 2e-4 of it; 1 % bounds that and the fitted digits.
  expect_ratio_near_1(delta_difference(30.0, {0.005, 0.0, 0.0}), 1e-2);
  expect_ratio_near_1(delta_difference(30.0, {0.015, 0.0, 0.0}), 1e-2);
  // At 6 deg the derived (81 - pi^2) / 192 is all but 0.4 % of it (gamma A^2).
  expect_ratio_near_1(delta_difference(6.0, {0.01, 0.0, 0.0}), 1e-2);
  // Coulomb and drag each with viscous damping, first order in each (X0 = 16 / (9 pi) at
  // small A): the swing with the loss less the swing without, against the formula's same
  // difference (the cross term and the loss's own even terms), to 2 % (the fitted A^2 and A^4
  // coefficients).
  for (const Eigen::Vector3d& with :
       {Eigen::Vector3d(0.01, 1e-3, 0.0), Eigen::Vector3d(0.01, 0.0, 5e-3)}) {
    const auto w = delta_difference(30.0, with);
    const auto wo = delta_difference(30.0, {0.01, 0.0, 0.0});
    expect_ratio_near_1({w.first - wo.first, w.second - wo.second}, 2e-2);
  }
  // Without viscous damping the swing is time-reversible: Coulomb alone leaves its even
  // theta_f^2 term, 3e-8 at 30 deg, a hundredth of its cross term with zeta = 0.01 above.
  const auto coulomb = delta_difference(30.0, {0.0, 1e-3, 0.0});
  EXPECT_LT(std::abs(coulomb.first), 1e-7);
  EXPECT_NEAR(coulomb.first, coulomb.second, 2e-8);
}

}  // namespace
}  // namespace gyrorig::calib
