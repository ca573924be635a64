// The pivot's losses (sim/src/pivot_losses.cpp): the torque laws as Simbody applies them, and
// the swing each produces against its closed form.
#include "../sim/src/pivot_losses.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/sim/simbody_access.hpp"
#include "sim_swing_analysis.hpp"

namespace gyrorig::sim {
namespace {

using testing::kDeg;
using testing::kPi;

RigSpec only(double viscous, double coulomb, double drag) {
  RigSpec s;
  s.pivot.viscous_Nms_per_rad = viscous;
  s.pivot.coulomb_Nm = coulomb;
  s.pivot.air_drag_Nms2_per_rad2 = drag;
  return s;
}

TrialSpec swing(double release_deg, double duration_s) {
  TrialSpec t;
  t.release_deg = release_deg;
  t.rest_s = 0.0;
  t.max_duration_s = duration_s;
  t.stop_amplitude_deg = 0.0;
  t.integrator_accuracy = 1e-9;
  return t;
}

TEST(PivotLosses, TorqueLaws) {
  EXPECT_EQ(coulomb_torque_Nm(0.002, 0.01, 0.0), 0.0);
  EXPECT_NEAR(coulomb_torque_Nm(0.002, 0.01, 1.0), -0.002, 1e-15);  // tanh(100) = 1
  EXPECT_NEAR(coulomb_torque_Nm(0.002, 0.01, -0.01), 0.002 * std::tanh(1.0), 1e-18);
  EXPECT_EQ(air_drag_torque_Nm(0.5, -2.0), 2.0);
  EXPECT_EQ(air_drag_torque_Nm(0.5, 2.0), -2.0);
}

// Simbody's pin acceleration at (theta, omega) is gravity plus exactly the three laws.
TEST(PivotLosses, SimbodyAppliesExactlyTheLaws) {
  const RigSpec s = only(0.02, 0.003, 0.001);
  const RigModel model(s);
  const RigConstants& c = model.constants();
  for (double w : {-3.0, -0.004, 0.0, 0.02, 2.5}) {
    const double th = 0.3;
    SimTK::State st = state_at(model, th, w);
    simbody_system(model).realize(st, SimTK::Stage::Acceleration);
    const double torque = -c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m * std::sin(th) -
                          0.02 * w + coulomb_torque_Nm(0.003, s.pivot.coulomb_smoothing_rad_s, w) +
                          air_drag_torque_Nm(0.001, w);
    EXPECT_NEAR(simbody_arm(model).getOneUDot(st, 0), torque / c.inertia_pivot_kg_m2, 1e-12) << w;
  }
}

// Coulomb only: each half swing loses 2 Tc / (m g d), so a full cycle 4 Tc / (m g d), and the
// amplitude falls on a straight line (the linear oscillator's result; at 10 deg the pendulum's
// sin makes it 0.5 % larger, and the tanh regularisation costs < 0.2 %: inside 2 %).
TEST(PivotLosses, CoulombAmplitudeFallsLinearly) {
  const RigSpec s = only(0.0, 0.004, 0.0);
  const RigModel model(s);
  const RigConstants& c = model.constants();
  const double per_cycle = 4 * 0.004 / (c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m);
  const TruthTrace tr = model.simulate(swing(10.0, 20.0));
  const auto a = testing::amplitudes(tr, 0.0, true);
  ASSERT_GE(a.size(), 12u);
  EXPECT_NEAR(-testing::slope_per_index(a) / per_cycle, 1.0, 0.02);
  // Linear, not exponential: the drop is the same early and late.
  const double early = a[0] - a[3], late = a[a.size() - 4] - a[a.size() - 1];
  EXPECT_NEAR(late / early, 1.0, 0.02);
}

// Viscous only, the exponential envelope is MobilityLinearDamper's c.
TEST(PivotLosses, ViscousAmplitudeFallsExponentially) {
  const RigModel model(only(0.02, 0.0, 0.0));
  const TruthTrace tr = model.simulate(swing(3.0, 20.0));
  const auto a = testing::amplitudes(tr, 0.0, false);
  // 20 s at a period of about 1.3 s: some 15 same-side peaks (an empty list would pass).
  ASSERT_GE(a.size(), 12u);
  const RigConstants& c = model.constants();
  // Successive same-side peaks one damped period apart: ratio exp(-zeta wn Td).
  const double expected = std::exp(-c.zeta * c.omega_n_rad_s * c.damped_period_s);
  for (std::size_t i = 1; i < a.size(); ++i) EXPECT_NEAR(a[i] / a[i - 1], expected, 2e-4);
}

// Air drag only: energy loss per cycle (8/3) k A^3 wn^2 against E = I wn^2 A^2 / 2 gives
// dA/dn = -(8/3)(k/I) A^2, so 1/A grows linearly by (8/3) k / I per cycle (small angles).
TEST(PivotLosses, AirDragMakesOneOverAmplitudeLinear) {
  const double k = 0.05;
  const RigModel model(only(0.0, 0.0, k));
  const TruthTrace tr = model.simulate(swing(3.0, 20.0));
  const auto a = testing::amplitudes(tr, 0.0, true);
  std::vector<double> inv;
  for (double x : a) inv.push_back(1.0 / x);
  const double expected = 8.0 / 3.0 * k / model.constants().inertia_pivot_kg_m2;
  // The averaging over a cycle is first order in the per-cycle loss (here ~1 %).
  EXPECT_NEAR(testing::slope_per_index(inv) / expected, 1.0, 0.02);
}

}  // namespace
}  // namespace gyrorig::sim
