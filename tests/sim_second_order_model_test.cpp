// The paper's linear model and its closed form (sim/src/second_order_model.cpp), and how it
// compares with the nonlinear Simbody pendulum.
#include "gyrorig/sim/second_order_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/sim/rig_model.hpp"
#include "sim_swing_analysis.hpp"

namespace gyrorig::sim {
namespace {

using testing::kDeg;
using testing::kPi;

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
  const double wn = 4.8, zeta = 0.05, x0 = -40 * kDeg;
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
  EXPECT_THROW(SecondOrderModel(0.0, 0.1, 0.1), std::invalid_argument);
  EXPECT_THROW(SecondOrderModel(4.0, -0.1, 0.1), std::invalid_argument);
  EXPECT_THROW(SecondOrderModel(std::nan(""), 0.1, 0.1), std::invalid_argument);
}

// At small angles the nonlinear Simbody pendulum (viscous loss only) is the paper's model:
// at 0.1 deg sin(theta) differs from theta by theta^2 / 6 = 5e-7, and the period by
// theta^2 / 16, whose phase drift over 20 s (15 cycles) is 2e-5 of the amplitude.
TEST(SecondOrderModel, MatchesSimbodyAtSmallAngles) {
  RigSpec s;
  s.pivot.coulomb_Nm = 0.0;
  s.pivot.air_drag_Nms2_per_rad2 = 0.0;
  s.pivot.viscous_Nms_per_rad = 0.02;
  s.environment.tilt_z_deg = 0.05;  // with a rest angle the model is about it
  const RigModel model(s);
  TrialSpec t;
  t.release_deg = 0.1;
  t.rest_s = 0.0;
  t.max_duration_s = 20.0;
  t.stop_amplitude_deg = 0.0;
  t.integrator_accuracy = 1e-10;
  const TruthTrace tr = model.simulate(t);
  const SecondOrderModel lin = SecondOrderModel::from_rig(model.constants(), 0.1 * kDeg);
  const double amp = std::abs(0.1 * kDeg - model.constants().rest_angle_deg * kDeg);
  const double wn = model.constants().omega_n_rad_s;
  double eq = 0, ew = 0, ea = 0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const PendulumState p = lin.at(tr.t_s[k]);
    eq = std::max(eq, std::abs(tr.theta_rad[k] - p.theta_rad));
    ew = std::max(ew, std::abs(tr.omega_rad_s[k] - p.omega_rad_s));
    ea = std::max(ea, std::abs(tr.alpha_rad_s2[k] - p.alpha_rad_s2));
  }
  EXPECT_LT(eq / amp, 1e-4);
  EXPECT_LT(ew / (amp * wn), 1e-4);
  EXPECT_LT(ea / (amp * wn * wn), 1e-4);
}

// At the paper's 40 deg the linear model runs 3.1 % fast (the elliptic period): after ten
// periods it is a third of a radian out of phase.
TEST(SecondOrderModel, DriftsFromSimbodyAtFortyDegrees) {
  RigSpec s;
  s.pivot.viscous_Nms_per_rad = 0.0;
  s.pivot.coulomb_Nm = 0.0;
  s.pivot.air_drag_Nms2_per_rad2 = 0.0;
  const RigModel model(s);
  TrialSpec t;
  t.rest_s = 0.0;
  t.max_duration_s = 15.0;
  t.stop_amplitude_deg = 0.0;
  const TruthTrace tr = model.simulate(t);
  const SecondOrderModel lin = SecondOrderModel::from_rig(model.constants(), -40 * kDeg);
  EXPECT_NEAR(testing::mean_period(tr, 0.0) / lin.damped_period_s() - 1.0, 0.0313, 0.0005);
  double worst = 0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    worst = std::max(worst, std::abs(tr.theta_rad[k] - lin.theta_rad(tr.t_s[k])));
  }
  EXPECT_GT(worst, 0.3);
}

}  // namespace
}  // namespace gyrorig::sim
