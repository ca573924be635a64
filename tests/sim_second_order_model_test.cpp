// The paper's linear model with the built rig's constants (sim/src/second_order_model.cpp),
// against the nonlinear Simbody pendulum.
#include "gyrorig/sim/second_order_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/sim/rig_model.hpp"
#include "sim_swing_analysis.hpp"

namespace gyrorig::sim {
namespace {

using testing::kDeg;
using testing::kPi;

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
  const core::SecondOrderModel lin = second_order_model(model.constants(), 0.1 * kDeg);
  const double amp = std::abs(0.1 * kDeg - model.constants().rest_angle_deg * kDeg);
  const double wn = model.constants().omega_n_rad_s;
  double eq = 0, ew = 0, ea = 0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const core::PendulumState p = lin.at(tr.t_s[k]);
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
  const core::SecondOrderModel lin = second_order_model(model.constants(), -40 * kDeg);
  EXPECT_NEAR(testing::mean_period(tr, 0.0) / lin.damped_period_s() - 1.0, 0.0313, 0.0005);
  double worst = 0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    worst = std::max(worst, std::abs(tr.theta_rad[k] - lin.theta_rad(tr.t_s[k])));
  }
  EXPECT_GT(worst, 0.3);
}

}  // namespace
}  // namespace gyrorig::sim
