// The paper's linear model and its closed form (core/src/second_order.cpp): the solution
// checked against its own differential equation and the Laplace form, in every regime.
#include "gyrorig/core/second_order.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::core {
namespace {

// The closed form solves the ODE with theta(0) = theta0, theta'(0) = 0 in every regime;
// its derivatives agree with central differences of theta.
TEST(SecondOrderModel, SolvesTheOdeInEveryRegime) {
  for (double zeta : {0.0, 0.01, 0.5, 0.999999, 1.0, 1.000001, 2.5}) {
    const SecondOrderModel m(4.0, zeta, 0.3, 0.05);
    const PendulumState s0 = m.at(0.0);
    EXPECT_NEAR(s0.theta_rad, 0.3, 1e-15) << zeta;
    EXPECT_EQ(s0.omega_rad_s, 0.0) << zeta;
    for (double t : {0.0, 0.13, 0.9, 2.7, 6.0}) {
      const PendulumState s = m.at(t);
      const double x = s.theta_rad - 0.05;
      EXPECT_NEAR(s.alpha_rad_s2 + 2 * zeta * 4.0 * s.omega_rad_s + 16.0 * x, 0.0, 1e-12)
          << zeta << " " << t;
      const double h = 1e-5;
      const double dq = (m.theta_rad(t + h) - m.theta_rad(t - h)) / (2 * h);
      const double dw = (m.omega_rad_s(t + h) - m.omega_rad_s(t - h)) / (2 * h);
      EXPECT_NEAR(dq, s.omega_rad_s, 1e-8) << zeta << " " << t;
      EXPECT_NEAR(dw, s.alpha_rad_s2, 1e-7) << zeta << " " << t;
    }
  }
}

// The textbook underdamped form, written independently.
TEST(SecondOrderModel, UnderdampedIsTheLaplaceSolution) {
  const double wn = 4.8, zeta = 0.05, x0 = -40 * kRadPerDeg;
  const SecondOrderModel m(wn, zeta, x0);
  const double wd = wn * std::sqrt(1 - zeta * zeta), s = zeta * wn;
  for (double t : {0.2, 1.0, 7.5}) {
    const double e = std::exp(-s * t);
    EXPECT_NEAR(m.theta_rad(t), x0 * e * (std::cos(wd * t) + s / wd * std::sin(wd * t)), 1e-15);
    EXPECT_NEAR(m.omega_rad_s(t), -x0 * wn * wn / wd * e * std::sin(wd * t), 1e-14);
  }
  EXPECT_NEAR(m.damped_period_s(), 2 * kPi / wd, 1e-15);
  EXPECT_TRUE(m.underdamped());
  EXPECT_FALSE(SecondOrderModel(4.0, 1.5, 0.1).underdamped());
  EXPECT_TRUE(std::isinf(SecondOrderModel(4.0, 1.5, 0.1).damped_period_s()));
}

TEST(SecondOrderModel, LongOverdampedTimesStayFinite) {
  const SecondOrderModel m(5.0, 40.0, 0.2);
  const PendulumState s = m.at(500.0);
  EXPECT_TRUE(std::isfinite(s.theta_rad) && std::isfinite(s.omega_rad_s));
  EXPECT_GT(s.theta_rad, 0.0);
  EXPECT_LT(s.theta_rad, 0.2);
}

TEST(SecondOrderModel, RejectsWhatHasNoSolution) {
  EXPECT_THROW(SecondOrderModel(0.0, 0.1, 0.1), InputError);
  EXPECT_THROW(SecondOrderModel(4.0, -0.1, 0.1), InputError);
  EXPECT_THROW(SecondOrderModel(std::nan(""), 0.1, 0.1), InputError);
}

}  // namespace
}  // namespace gyrorig::core
