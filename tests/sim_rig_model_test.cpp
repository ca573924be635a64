// The trial (sim/src/rig_model.cpp) against closed forms: energy, small- and large-angle
// periods, viscous log decrement, dead weights, level error, the rest period, the stop rule,
// the truth grid against Simbody's own state, and concurrent runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "gyrorig/sim/simbody_access.hpp"
#include "sim_swing_analysis.hpp"

namespace gyrorig::sim {
namespace {

using testing::kDeg;
using testing::kPi;

RigSpec lossless() {
  RigSpec s;
  s.pivot.viscous_Nms_per_rad = 0.0;
  s.pivot.coulomb_Nm = 0.0;
  s.pivot.air_drag_Nms2_per_rad2 = 0.0;
  return s;
}

TrialSpec swing(double release_deg, double duration_s, double accuracy) {
  TrialSpec t;
  t.release_deg = release_deg;
  t.rest_s = 0.0;
  t.max_duration_s = duration_s;
  t.stop_amplitude_deg = 0.0;
  t.integrator_accuracy = accuracy;
  return t;
}

TEST(RigModel, EnergyIsConservedWithoutLosses) {
  const RigModel model(lossless());
  const TruthTrace tr = model.simulate(swing(-40.0, 60.0, 1e-8));
  ASSERT_NEAR(tr.t_s.back(), 60.0, 1e-12);
  // Simbody's own kinetic + potential energy at the trace's states (every 10 ms).
  const auto& sys = simbody_system(model);
  auto energy = [&](std::size_t k) {
    SimTK::State s = state_at(model, tr.theta_rad[k], tr.omega_rad_s[k]);
    sys.realize(s, SimTK::Stage::Dynamics);
    return sys.calcEnergy(s);
  };
  const double e0 = energy(0);
  // Relative to the swing's energy (kinetic at the bottom), not to Simbody's potential zero.
  const SimTK::State bottom = state_at(model, 0.0);
  sys.realize(bottom, SimTK::Stage::Dynamics);
  const double swing_energy = e0 - sys.calcEnergy(bottom);
  double worst = 0.0;
  for (std::size_t k = 0; k < tr.size(); k += 20) {
    worst = std::max(worst, std::abs(energy(k) - e0) / swing_energy);
  }
  // The bound; at accuracy 1e-8 the drift measured 1e-7 (docs/performance_physics.md).
  EXPECT_LT(worst, 1e-6);
}

TEST(RigModel, SmallSwingPeriodIsTheLinearOne) {
  const RigModel model(lossless());
  const RigConstants& c = model.constants();
  const TruthTrace tr = model.simulate(swing(1.0, 30.0, 1e-9));
  const double T = testing::mean_period(tr, 0.0);
  const double T_lin =
      2 * kPi *
      std::sqrt(c.inertia_pivot_kg_m2 / (c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m));
  // At 1 deg the finite-amplitude lengthening is theta0^2 / 16 = 1.9e-5: inside 1e-4.
  EXPECT_NEAR(T / T_lin - 1.0, 0.0, 1e-4);
  EXPECT_GT(T, T_lin);
}

TEST(RigModel, LargeSwingPeriodIsTheEllipticOne) {
  const RigModel model(lossless());
  const RigConstants& c = model.constants();
  const TruthTrace tr = model.simulate(swing(-40.0, 30.0, 1e-9));
  const double T = testing::mean_period(tr, 0.0);
  // libstdc++'s comp_ellint_1 takes the modulus k.
  const double T_exact = 4.0 * std::comp_ellint_1(std::sin(20.0 * kDeg)) / c.omega_n_rad_s;
  EXPECT_NEAR(T / T_exact - 1.0, 0.0, 1e-4);
  // The paper's linear model is 3.1 % short here.
  const double T_lin = 2 * kPi / c.omega_n_rad_s;
  EXPECT_NEAR(T / T_lin - 1.0, 0.0313, 0.001);
}

TEST(RigModel, ViscousLogDecrementGivesZeta) {
  RigSpec s = lossless();
  s.pivot.viscous_Nms_per_rad = 0.03;
  const RigModel model(s);
  const TruthTrace tr = model.simulate(swing(2.0, 20.0, 1e-9));
  const auto a = testing::amplitudes(tr, 0.0, true);
  ASSERT_GE(a.size(), 10u);
  const double n = static_cast<double>(a.size() - 1);
  const double delta = std::log(a.front() / a.back()) / n;
  const double zeta = delta / std::sqrt(4 * kPi * kPi + delta * delta);
  EXPECT_NEAR(zeta / model.constants().zeta, 1.0, 0.01);
  // And the damped period is the formula's.
  EXPECT_NEAR(testing::mean_period(tr, 0.0) / model.constants().damped_period_s, 1.0, 1e-4);
}

TEST(RigModel, DeadWeightsSwingLongerAtTheirPredictedZetaAndOmega) {
  RigSpec plain;  // the paper rig's losses
  RigSpec dead = plain;
  PartSpec w;
  w.radius_m = 0.02, w.length_m = 0.01, w.mass_kg = 0.2, w.distance_m = 0.49;
  dead.dead_weights = {w};
  const RigModel a(plain), b(dead);
  ASSERT_LT(b.constants().zeta, a.constants().zeta);
  // Viscous only, small angle: the measured zeta and omega_n are the formulas' (checked
  // against hand sums in sim_rig_build_test).
  RigSpec dead_viscous = dead;
  dead_viscous.pivot.coulomb_Nm = 0.0;
  dead_viscous.pivot.air_drag_Nms2_per_rad2 = 0.0;
  const RigModel bv(dead_viscous);
  const TruthTrace tv = bv.simulate(swing(2.0, 30.0, 1e-9));
  const auto amp = testing::amplitudes(tv, 0.0, true);
  const double delta = std::log(amp.front() / amp.back()) / static_cast<double>(amp.size() - 1);
  const double zeta = delta / std::sqrt(4 * kPi * kPi + delta * delta);
  EXPECT_NEAR(zeta / bv.constants().zeta, 1.0, 0.01);
  const double wd = 2 * kPi / testing::mean_period(tv, 0.0);
  EXPECT_NEAR(wd / std::sqrt(1 - zeta * zeta) / bv.constants().omega_n_rad_s, 1.0, 1e-4);
  // The paper: with all the losses, from -40 deg, it swings longer.
  TrialSpec t;
  t.rest_s = 0.0;
  t.max_duration_s = 300.0;
  const TruthTrace ta = a.simulate(t), tb = b.simulate(t);
  ASSERT_TRUE(ta.stopped_by_amplitude && tb.stopped_by_amplitude);
  EXPECT_GT(tb.stop_t_s, 1.2 * ta.stop_t_s);
}

TEST(RigModel, LevelErrorShiftsTheRestAngleByTheInPlaneTilt) {
  RigSpec s = lossless();
  s.pivot.viscous_Nms_per_rad = 0.3;  // zeta ~ 0.24: settles within seconds
  s.environment.tilt_x_deg = 3.0;
  s.environment.tilt_z_deg = 1.5;
  const RigModel model(s);
  const TruthTrace tr = model.simulate(swing(0.0, 30.0, 1e-9));
  // The platform turned by +1.5 deg in the swing plane: the arm hangs 1.5 deg the other way
  // relative to the frame (and so to the potentiometer).
  EXPECT_NEAR(tr.theta_rad.back(), -1.5 * kDeg, 1e-9);
  EXPECT_NEAR(model.constants().rest_angle_deg, -1.5, 1e-12);
  // The out-of-plane tilt leaves g cos(tilt_x) to swing the pendulum.
  RigSpec level = lossless();
  const double ratio = model.constants().omega_n_rad_s / RigModel(level).constants().omega_n_rad_s;
  EXPECT_NEAR(ratio, std::sqrt(std::cos(3.0 * kDeg)), 1e-14);
  // At rest the board feels gravity only: |f| = g.
  const auto& f = tr.imu_f_I_m_s2.back();
  EXPECT_NEAR(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]), 9.81, 1e-8);
}

TEST(RigModel, HeldAtTheStopperThenReleased) {
  const RigModel model(lossless());
  TrialSpec t = swing(-40.0, 5.0, 1e-8);
  t.rest_s = 2.0;
  const TruthTrace tr = model.simulate(t);
  EXPECT_EQ(tr.release_t_s, 2.0);
  EXPECT_EQ(tr.rate_Hz, 2000.0);
  const std::size_t release = 4000;  // t = 2 s on the 2 kHz grid
  ASSERT_EQ(tr.t_s[release], 2.0);
  const auto& g = tr.imu_geometry.gravity_G_m_s2;
  for (std::size_t k = 0; k < release; ++k) {
    ASSERT_EQ(tr.theta_rad[k], -40.0 * kDeg);
    ASSERT_EQ(tr.omega_rad_s[k], 0.0);
    ASSERT_EQ(tr.alpha_rad_s2[k], 0.0);
    ASSERT_EQ(tr.imu_w_I_rad_s[k], (std::array<double, 3>{0, 0, 0}));
  }
  // Gravity only: with the default mounting the board's z is up the arm.
  const double c = std::cos(-40.0 * kDeg), s = std::sin(-40.0 * kDeg);
  EXPECT_NEAR(tr.imu_f_I_m_s2[0][2], -(-s * g[0] + c * g[1]), 1e-12);
  // At the release the arm is free: alpha = -(m g d / I) sin(theta0), omega still zero.
  const RigConstants& k = model.constants();
  EXPECT_EQ(tr.theta_rad[release], -40.0 * kDeg);
  EXPECT_EQ(tr.omega_rad_s[release], 0.0);
  EXPECT_NEAR(tr.alpha_rad_s2[release], -k.omega_n_rad_s * k.omega_n_rad_s * s, 1e-12);
  EXPECT_NEAR(tr.t_s.back(), 7.0, 1e-12);
  EXPECT_EQ(tr.size(), 14001u);
}

TEST(RigModel, StopsAtTheFirstPeakBelowTheThresholdPlusPostStop) {
  const RigModel model{RigSpec{}};
  TrialSpec t;
  t.rest_s = 1.0;
  t.post_stop_s = 2.0;
  t.stop_amplitude_deg = 10.0;  // reached after a few tens of seconds with the paper losses
  const TruthTrace tr = model.simulate(t);
  ASSERT_TRUE(tr.stopped_by_amplitude);
  const auto peaks = testing::turning_points(tr);
  std::size_t first_below = peaks.size();
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    if (std::abs(peaks[i].theta_rad) < 10.0 * kDeg) {
      first_below = i;
      break;
    }
  }
  ASSERT_LT(first_below, peaks.size());
  ASSERT_GT(first_below, 0u);
  EXPECT_NEAR(peaks[first_below].t_s, tr.stop_t_s, 1e-6);
  EXPECT_GT(std::abs(peaks[first_below - 1].theta_rad), 10.0 * kDeg);
  EXPECT_NEAR(tr.t_s.back(), tr.stop_t_s + 2.0, 1.0 / 2000.0);
  // Without losses nothing stops it but max_duration_s.
  const TruthTrace free = RigModel(lossless()).simulate(swing(-40.0, 3.0, 1e-8));
  EXPECT_FALSE(free.stopped_by_amplitude);
  EXPECT_EQ(free.stop_t_s, 3.0);
}

struct GridError {
  double q = 0, u = 0, a = 0;
};

// The trace against Simbody's own state at the trace's (interpolated) sample times, from an
// independent run stepping exactly to each time at a far tighter accuracy.
GridError grid_error(const RigModel& model, const TrialSpec& t) {
  const TruthTrace tr = model.simulate(t);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(1, tr.size() - 1);
  std::vector<std::size_t> ks(200);
  for (auto& k : ks) k = pick(rng);
  std::sort(ks.begin(), ks.end());

  const auto& sys = simbody_system(model);
  SimTK::RungeKuttaMersonIntegrator integ(sys);
  integ.setAccuracy(1e-14);
  integ.setAllowInterpolation(false);  // land exactly on each time
  SimTK::TimeStepper stepper(sys, integ);
  stepper.initialize(state_at(model, t.release_deg * kDeg));
  const auto& arm = simbody_arm(model);
  GridError e;
  for (std::size_t k : ks) {
    stepper.stepTo(tr.t_s[k]);
    const SimTK::State& ref = integ.getState();
    EXPECT_NEAR(ref.getTime(), tr.t_s[k], 1e-12);
    sys.realize(ref, SimTK::Stage::Acceleration);
    e.q = std::max(e.q, std::abs(tr.theta_rad[k] - arm.getOneQ(ref, 0)));
    e.u = std::max(e.u, std::abs(tr.omega_rad_s[k] - arm.getOneU(ref, 0)));
    e.a = std::max(e.a, std::abs(tr.alpha_rad_s2[k] - arm.getOneUDot(ref, 0)));
  }
  return e;
}

TEST(RigModel, TruthGridMatchesSimbodyStatesAtRandomTimes) {
  RigSpec s;  // every loss on: the interpolation must follow the Coulomb reversals too
  s.environment.tilt_z_deg = 0.7;
  const RigModel model(s);
  // Scales: theta 0.7 rad, omega 3.3 rad/s, alpha 15 rad/s^2. At 1e-10 over 3 s theta is off
  // by the integrator's own error (~1e-9); alpha, the quintic's second derivative, carries
  // the step-to-step scatter of the integrator's solution (~1e-13 rad) over h^2 (~1e-5 s^2).
  // The quintic's own truncation error is far below both (~1e-9 in alpha at h = 3.5 ms).
  const GridError tight = grid_error(model, swing(-40.0, 3.0, 1e-10));
  EXPECT_LT(tight.q, 3e-9);
  EXPECT_LT(tight.u, 2e-8);
  EXPECT_LT(tight.a, 5e-6);
  // Both shrink with the accuracy, so neither is the interpolation's.
  const GridError tighter = grid_error(model, swing(-40.0, 3.0, 1e-12));
  EXPECT_LT(tighter.q, tight.q / 10);
  EXPECT_LT(tighter.a, tight.a / 10);
  // At the default accuracy over 10 s: the phase drift the performance table reports.
  const GridError loose = grid_error(model, swing(-40.0, 10.0, TrialSpec{}.integrator_accuracy));
  EXPECT_LT(loose.q, 1e-4);
  EXPECT_LT(loose.u, 5e-4);
  EXPECT_LT(loose.a, 5e-3);
}

TEST(RigModel, ConcurrentTrialsOnOneModelAreIdentical) {
  const RigModel model{RigSpec{}};
  TrialSpec t;
  t.max_duration_s = 10.0;
  const TruthTrace reference = model.simulate(t);
  TruthTrace a, b;
  std::thread ta([&] { a = model.simulate(t); });
  std::thread tb([&] { b = model.simulate(t); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.theta_rad, reference.theta_rad);
  EXPECT_EQ(b.theta_rad, reference.theta_rad);
  EXPECT_EQ(a.imu_f_I_m_s2, reference.imu_f_I_m_s2);
  EXPECT_EQ(b.alpha_rad_s2, reference.alpha_rad_s2);
}

TEST(RigModel, ReportsProgressUpToOne) {
  const RigModel model{RigSpec{}};
  std::vector<double> seen;
  model.simulate(swing(-40.0, 5.0, 1e-6), [&](double f) { seen.push_back(f); });
  ASSERT_GE(seen.size(), 10u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  EXPECT_EQ(seen.back(), 1.0);
}

TEST(RigModel, RejectsTrialsOutOfRange) {
  const RigModel model{RigSpec{}};
  TrialSpec t;
  t.release_deg = 171.0;
  EXPECT_THROW(model.simulate(t), std::invalid_argument);
  t = TrialSpec{};
  t.internal_rate_Hz = 0.0;
  EXPECT_THROW(model.simulate(t), std::invalid_argument);
  t = TrialSpec{};
  t.integrator_accuracy = std::nan("");
  EXPECT_THROW(model.simulate(t), std::invalid_argument);
  t = TrialSpec{};
  t.max_duration_s = -1.0;
  EXPECT_THROW(model.simulate(t), std::invalid_argument);
}

}  // namespace
}  // namespace gyrorig::sim
