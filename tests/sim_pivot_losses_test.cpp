// The pivot's losses (sim/src/pivot_losses.cpp): the torque laws as Simbody applies them, and
// the swing each produces against its closed form.
#include "../sim/src/pivot_losses.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../sim/src/rig_model_impl.hpp"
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
  // Unheld (a state set up by hand): the kinetic torque of its own speed, none at rest.
  EXPECT_EQ(coulomb_torque_Nm(0.002, 0, 0.0), 0.0);
  EXPECT_EQ(coulomb_torque_Nm(0.002, 0, 1.0), -0.002);
  EXPECT_EQ(coulomb_torque_Nm(0.002, 0, -1e-12), 0.002);
  // Held by the trial for a slip phase: the phase's direction, whatever the speed.
  EXPECT_EQ(coulomb_torque_Nm(0.002, 1, -0.5), -0.002);
  EXPECT_EQ(coulomb_torque_Nm(0.002, -1, 0.0), 0.002);
  EXPECT_EQ(air_drag_torque_Nm(0.5, -2.0), 2.0);
  EXPECT_EQ(air_drag_torque_Nm(0.5, 2.0), -2.0);
}

// Simbody's pin acceleration at (theta, omega) is gravity plus exactly the three laws, and the
// slip direction held in the State is the one the Coulomb torque uses.
TEST(PivotLosses, SimbodyAppliesExactlyTheLaws) {
  const RigSpec s = only(0.02, 0.003, 0.001);
  const RigModel model(s);
  const RigConstants& c = model.constants();
  const auto& coulomb = model.impl().coulomb;
  ASSERT_TRUE(coulomb.has_value());
  for (int slip : {0, 1, -1}) {
    for (double w : {-3.0, -0.004, 0.0, 0.02, 2.5}) {
      const double th = 0.3;
      SimTK::State st = state_at(model, th, w);
      EXPECT_EQ(coulomb->slip_sign(st), 0);  // the default: unheld
      coulomb->set_slip_sign(st, slip);
      EXPECT_EQ(coulomb->slip_sign(st), slip);
      simbody_system(model).realize(st, SimTK::Stage::Acceleration);
      const double torque =
          -c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m * std::sin(th) - 0.02 * w +
          coulomb_torque_Nm(0.003, slip, w) + air_drag_torque_Nm(0.001, w);
      EXPECT_NEAR(simbody_arm(model).getOneUDot(st, 0), torque / c.inertia_pivot_kg_m2, 1e-12)
          << slip << " " << w;
    }
  }
  EXPECT_FALSE(RigModel(only(0.02, 0.0, 0.001)).impl().coulomb.has_value());
}

// The trial's switch: hold(slip) applies -Tc * slip whatever the speed and hold(0) no Coulomb
// torque at all (not the kinetic law's), and after the first call a switch leaves the State
// realized through Velocity (it invalidates Dynamics only, so a turning point's realizations
// start there, not at Instance).
TEST(PivotLosses, TheTrialsHoldSwitchesOnlyTheDynamics) {
  const RigSpec s = only(0.02, 0.003, 0.001);
  const RigModel model(s);
  const RigConstants& c = model.constants();
  const auto& coulomb = model.impl().coulomb;
  ASSERT_TRUE(coulomb.has_value());
  const double th = -0.2;
  for (double w : {-1.5, 0.0, 0.03}) {
    SimTK::State st = state_at(model, th, w);
    coulomb->hold(st, 1);
    for (int slip : {-1, 0, 1, 0, -1}) {
      simbody_system(model).realize(st, SimTK::Stage::Acceleration);
      coulomb->hold(st, slip);
      EXPECT_EQ(st.getSystemStage(), SimTK::Stage::Velocity) << slip << " " << w;
      EXPECT_EQ(coulomb->slip_sign(st), slip);
      simbody_system(model).realize(st, SimTK::Stage::Acceleration);
      const double torque =
          -c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m * std::sin(th) - 0.02 * w -
          0.003 * slip + air_drag_torque_Nm(0.001, w);
      EXPECT_NEAR(simbody_arm(model).getOneUDot(st, 0), torque / c.inertia_pivot_kg_m2, 1e-12)
          << slip << " " << w;
    }
  }
}

// Coulomb only: each half swing loses 2 Tc / (m g d), so a full cycle 4 Tc / (m g d), and the
// amplitude falls on a straight line (the linear oscillator's result; at 10 deg the pendulum's
// sin makes it larger by (A1^2 + A2^2) / 12, at most 0.5 %: inside 1 %).
TEST(PivotLosses, CoulombAmplitudeFallsLinearly) {
  const RigSpec s = only(0.0, 0.004, 0.0);
  const RigModel model(s);
  const RigConstants& c = model.constants();
  const double per_cycle = 4 * 0.004 / (c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m);
  const TruthTrace tr = model.simulate(swing(10.0, 20.0));
  const auto a = testing::amplitudes(tr, 0.0, true);
  ASSERT_GE(a.size(), 12u);
  EXPECT_NEAR(-testing::slope_per_index(a) / per_cycle, 1.0, 0.01);
  // Linear, not exponential: the drop is the same early and late.
  const double early = a[0] - a[3], late = a[a.size() - 4] - a[a.size() - 1];
  EXPECT_NEAR(late / early, 1.0, 0.01);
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

// ---- Stick/slip against the closed forms of a Coulomb-only pendulum (k = m g d).
// Between turning points theta_i and theta_{i+1} energy balances exactly:
// k (cos theta_{i+1} - cos theta_i) = Tc |theta_i - theta_{i+1}|, and at each the arm sticks
// for good once k |sin theta| <= Tc (static = kinetic friction).

double gravity_stiffness_Nm(const RigModel& model) {
  const RigConstants& c = model.constants();
  return c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m;
}

// The next turning point after one at theta (not stuck there): the root of the energy balance
// beyond the slip's centre asin(Tc / k), by bisection (h > 0 at the centre, < 0 at -|theta|).
double next_turning_point(double theta, double k, double tc) {
  const double a = std::abs(theta);
  auto h = [&](double y) { return k * (std::cos(y) - std::cos(a)) - tc * (a - y); };
  double lo = -a, hi = std::asin(tc / k);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (h(mid) < 0.0 ? lo : hi) = mid;
  }
  const double y = 0.5 * (lo + hi);  // for theta > 0; the mirror image otherwise
  return theta > 0.0 ? y : -y;
}

// Every turning point from the release to where the arm sticks (the release first).
std::vector<double> predicted_turning_points(double release, double k, double tc) {
  std::vector<double> out{release};
  while (k * std::abs(std::sin(out.back())) > tc) {
    out.push_back(next_turning_point(out.back(), k, tc));
  }
  return out;
}

// Small angles: the drop per half swing is 2 Tc / k, the arm sticks in the dead band
// |theta| <= Tc / k after a whole number of half swings, each pi / omega_n long, and is still
// from then on.
TEST(PivotLosses, CoulombSticksInTheDeadBandAfterWholeHalfSwings) {
  const double tc = 0.0021;
  const RigModel model(only(0.0, tc, 0.0));
  const double k = gravity_stiffness_Nm(model), wn = model.constants().omega_n_rad_s;
  const double release = 1.0 * kDeg;
  const auto expected = predicted_turning_points(release, k, tc);
  // Not a borderline case: the last turning point is well inside the dead band, the one
  // before it well outside.
  const std::size_t n = expected.size();
  ASSERT_GE(n, 8u);
  ASSERT_LT(std::abs(expected[n - 1]), 0.8 * tc / k);
  ASSERT_GT(std::abs(expected[n - 2]), 1.2 * tc / k);

  TrialSpec trial = swing(1.0, 30.0);
  trial.post_stop_s = 2.0;  // to see it stay
  const TruthTrace tr = model.simulate(trial);
  const auto peaks = testing::turning_points(tr);
  ASSERT_EQ(peaks.size(), n - 1);
  double half_swings_s = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    // The linear law, to the pendulum's (A1^2 + A2^2) / 12 < 6e-5 relative at 1 deg.
    const double drop = std::abs(expected[i]) - std::abs(expected[i + 1]);
    EXPECT_NEAR(drop / (2 * tc / k), 1.0, 6e-5) << i;
    EXPECT_NEAR(peaks[i].theta_rad, expected[i + 1], 1e-9) << i;
    // A half swing about its centre takes pi / omega_n (1 + A^2 / 16) to leading order.
    const double amp = std::abs(expected[i]) - tc / k;  // about its centre, Tc / k aside
    half_swings_s += kPi / wn * (1.0 + amp * amp / 16.0);
  }
  // The trial stops where the arm sticks: the last turning point.
  EXPECT_TRUE(tr.stopped_by_amplitude);
  EXPECT_NEAR(tr.stop_t_s - tr.release_t_s, half_swings_s, 1e-6 * half_swings_s);
  EXPECT_NEAR(tr.stop_t_s, peaks.back().t_s, 1e-3);
  EXPECT_NEAR(tr.t_s.back(), tr.stop_t_s + 2.0, 1.0 / tr.rate_Hz);
  std::size_t still = 0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr.t_s[i] < tr.stop_t_s) continue;
    ++still;
    if (still == 1) continue;  // the sample at or just after the turning point
    EXPECT_EQ(tr.theta_rad[i], tr.theta_rad.back());
    EXPECT_EQ(tr.omega_rad_s[i], 0.0);
    EXPECT_EQ(tr.alpha_rad_s2[i], 0.0);
  }
  EXPECT_GE(still, 3999u);
  EXPECT_NEAR(tr.theta_rad.back(), expected.back(), 1e-9);
  EXPECT_LE(std::abs(tr.theta_rad.back()), tc / k);
}

// Large angles: every turning point from a 10 deg release follows the exact energy balance,
// and all along the swing the energy lost equals Tc times the path length of theta.
TEST(PivotLosses, CoulombDissipatesTcTimesThePathLength) {
  const double tc = 0.013;
  const RigModel model(only(0.0, tc, 0.0));
  const double k = gravity_stiffness_Nm(model), inertia = model.constants().inertia_pivot_kg_m2;
  const auto expected = predicted_turning_points(10.0 * kDeg, k, tc);
  ASSERT_GE(expected.size(), 15u);
  TrialSpec trial = swing(10.0, 30.0);
  trial.post_stop_s = 1.0;
  const TruthTrace tr = model.simulate(trial);
  const auto peaks = testing::turning_points(tr);
  ASSERT_EQ(peaks.size(), expected.size() - 1);
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    EXPECT_NEAR(peaks[i].theta_rad, expected[i + 1], 1e-9) << i;
  }
  auto energy = [&](std::size_t i) {
    return 0.5 * inertia * tr.omega_rad_s[i] * tr.omega_rad_s[i] +
           k * (1.0 - std::cos(tr.theta_rad[i]));
  };
  const double e0 = energy(0);
  double path_rad = 0.0, worst = 0.0;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    path_rad += std::abs(tr.theta_rad[i] - tr.theta_rad[i - 1]);
    worst = std::max(worst, std::abs(e0 - energy(i) - tc * path_rad) / e0);
  }
  // Summing |d theta| sample to sample cuts each turning point's corner short by at most
  // alpha h^2 / 4 (alpha < 4 rad/s^2, h = 0.5 ms): 2.5e-7 rad each, 20 of them, times Tc
  // against e0 = 0.045 J is 1.4e-6 (measured 3.4e-7); the integrator's error is far below.
  EXPECT_LT(worst, 2e-6);
  double expected_path_rad = 0.0;  // the whole swing was summed
  for (std::size_t i = 0; i + 1 < expected.size(); ++i) {
    expected_path_rad += std::abs(expected[i] - expected[i + 1]);
  }
  EXPECT_NEAR(path_rad, expected_path_rad, 20 * 2.5e-7);
}

// A Coulomb torque at or above gravity's at the release holds the arm at the stopper: it
// stays put (exactly, not creeping) and the trial ends at once; just below it, the arm breaks
// away to the one turning point the energy balance gives and sticks there. Stiff friction
// costs nothing: there is nothing to integrate.
TEST(PivotLosses, CoulombAboveGravityAtTheReleaseHoldsTheArm) {
  const RigModel probe(only(0.0, 1.0, 0.0));
  const double k = gravity_stiffness_Nm(probe), release = -40.0 * kDeg;
  const double at_release = k * std::abs(std::sin(release));
  for (double tc : {100.0, 10.0, 1.001 * at_release}) {
    RigSpec s = RigSpec{};  // the paper rig, all losses on
    s.pivot.coulomb_Nm = tc;
    TrialSpec trial = swing(-40.0, 120.0);
    trial.rest_s = 1.0;
    trial.post_stop_s = 0.5;
    const TruthTrace tr = RigModel(s).simulate(trial);
    EXPECT_TRUE(tr.stopped_by_amplitude) << tc;
    EXPECT_EQ(tr.stop_t_s, tr.release_t_s) << tc;
    EXPECT_NEAR(tr.t_s.back(), 1.5, 1e-12) << tc;
    for (std::size_t i = 0; i < tr.size(); ++i) {
      ASSERT_EQ(tr.theta_rad[i], release) << tc;
      ASSERT_EQ(tr.omega_rad_s[i], 0.0) << tc;
      ASSERT_EQ(tr.alpha_rad_s2[i], 0.0) << tc;
    }
  }
  const double tc = 0.999 * at_release;
  const RigModel model(only(0.0, tc, 0.0));
  TrialSpec trial = swing(-40.0, 120.0);
  trial.post_stop_s = 1.0;
  const TruthTrace tr = model.simulate(trial);
  const auto expected = predicted_turning_points(release, k, tc);
  ASSERT_EQ(expected.size(), 2u);  // it sticks at the first turning point
  EXPECT_NEAR(tr.theta_rad.back(), expected[1], 1e-9);
  EXPECT_GT(tr.theta_rad.back() - release, 1e-3);  // it did move
  EXPECT_TRUE(tr.stopped_by_amplitude);
  EXPECT_LT(tr.stop_t_s - tr.release_t_s, 1.0);
}

}  // namespace
}  // namespace gyrorig::sim
