// resample() (sim/src/resample.cpp): exact on coincident samples, the simulation's own grid
// otherwise.
#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/sim/rig_model.hpp"

namespace gyrorig::sim {
namespace {

TrialSpec trial_at(double rate_Hz) {
  TrialSpec t;
  t.rest_s = 1.0;
  t.max_duration_s = 10.0;
  t.stop_amplitude_deg = 0.0;
  t.internal_rate_Hz = rate_Hz;
  t.integrator_accuracy = 1e-9;
  return t;
}

TEST(Resample, DividingRatesPickEveryNthSampleExactly) {
  const RigModel model{RigSpec{}};
  const TruthTrace fine = model.simulate(trial_at(2000.0));
  const TruthTrace coarse = resample(fine, 200.0);
  EXPECT_EQ(coarse.rate_Hz, 200.0);
  EXPECT_EQ(coarse.release_t_s, fine.release_t_s);
  ASSERT_EQ(coarse.size(), (fine.size() - 1) / 10 + 1);
  for (std::size_t j = 0; j < coarse.size(); ++j) {
    const std::size_t k = 10 * j;
    ASSERT_EQ(coarse.t_s[j], fine.t_s[k]);
    ASSERT_EQ(coarse.theta_rad[j], fine.theta_rad[k]);
    ASSERT_EQ(coarse.omega_rad_s[j], fine.omega_rad_s[k]);
    ASSERT_EQ(coarse.alpha_rad_s2[j], fine.alpha_rad_s2[k]);
    ASSERT_EQ(coarse.imu_w_I_rad_s[j], fine.imu_w_I_rad_s[k]);
    ASSERT_EQ(coarse.imu_f_I_m_s2[j], fine.imu_f_I_m_s2[k]);
  }
  // The same rate is the identity.
  const TruthTrace same = resample(fine, 2000.0);
  EXPECT_EQ(same.theta_rad, fine.theta_rad);
  EXPECT_EQ(same.imu_f_I_m_s2, fine.imu_f_I_m_s2);
}

// 2000 -> 300 Hz shares only every 20th sample; the others are interpolated from the 2 kHz
// samples and must agree with a simulation sampled at 300 Hz directly. From samples 0.5 ms
// apart the quintic's truncation error is ~1e-20; what is left is where a 0.5 ms interval
// straddles an integrator step, at which the piecewise quintic's higher derivatives jump by
// the steps' scatter (sim_rig_model_test: ~1e-6 rad/s^2 in alpha at accuracy 1e-10, so
// ~1e-5 here at 1e-9). At a turning point alpha itself jumps, by 2 Tc / I (Coulomb friction
// reverses): a quintic through the two samples around it smears that jump over h = 0.5 ms,
// so there the bounds are the jump's, at most da in alpha, da h / 4 in omega, da h^2 / 8 in
// theta (measured 2.6e-3 rad/s^2, 2.1e-7 rad/s and 1.7e-11 rad, against 1.5e-2, 1.9e-6, 4.8e-10).
TEST(Resample, OtherRatesMatchADirectSimulation) {
  const RigModel model{RigSpec{}};
  const TruthTrace fine = model.simulate(trial_at(2000.0));
  const TruthTrace coarse = resample(fine, 300.0);
  const TruthTrace direct = model.simulate(trial_at(300.0));
  const double jump = 2.0 * model.spec().pivot.coulomb_Nm / model.constants().inertia_pivot_kg_m2;
  const double h = 1.0 / fine.rate_Hz, r = model.spec().imu.distance_m;
  ASSERT_EQ(coarse.size(), direct.size());
  std::size_t at_turning_points = 0;
  for (std::size_t j = 0; j < coarse.size(); ++j) {
    ASSERT_EQ(coarse.t_s[j], direct.t_s[j]);
    const auto k = static_cast<std::size_t>(coarse.t_s[j] * fine.rate_Hz);
    const bool turns =
        k + 1 < fine.size() && !(fine.omega_rad_s[k] * fine.omega_rad_s[k + 1] > 0.0);
    at_turning_points += turns;
    const double da = turns ? jump : 5e-5;
    ASSERT_NEAR(coarse.theta_rad[j], direct.theta_rad[j], turns ? da * h * h / 8 : 1e-12) << j;
    ASSERT_NEAR(coarse.omega_rad_s[j], direct.omega_rad_s[j], turns ? da * h / 4 : 2e-9) << j;
    ASSERT_NEAR(coarse.alpha_rad_s2[j], direct.alpha_rad_s2[j], da) << j;
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(coarse.imu_w_I_rad_s[j][i], direct.imu_w_I_rad_s[j][i],
                  turns ? da * h / 4 : 2e-9);
      ASSERT_NEAR(coarse.imu_f_I_m_s2[j][i], direct.imu_f_I_m_s2[j][i], turns ? da * r : 2e-5);
    }
  }
  // 10 s of swing at omega_n 4.78 rad/s turns 15 times; a few of those fall between samples
  // that 300 Hz does not share with 2 kHz.
  EXPECT_GE(at_turning_points, 1u);
}

// A release between two output samples: rest values before it, the swing after it, never
// an interpolation across the jump in alpha.
TEST(Resample, NeverInterpolatesAcrossTheRelease) {
  const RigModel model{RigSpec{}};
  TrialSpec t = trial_at(2000.0);
  t.rest_s = 1.0 + 1.0 / 600.0;  // between 300 Hz samples
  const TruthTrace coarse = resample(model.simulate(t), 300.0);
  TrialSpec direct_trial = t;
  direct_trial.internal_rate_Hz = 300.0;
  const TruthTrace direct = model.simulate(direct_trial);
  ASSERT_EQ(coarse.size(), direct.size());
  for (std::size_t j = 295; j < 310; ++j) {
    ASSERT_NEAR(coarse.alpha_rad_s2[j], direct.alpha_rad_s2[j], 5e-5) << j;
    ASSERT_NEAR(coarse.theta_rad[j], direct.theta_rad[j], 1e-12) << j;
  }
}

TEST(Resample, RejectsRatesAboveTheTraceOrNotPositive) {
  const RigModel model{RigSpec{}};
  TrialSpec t = trial_at(2000.0);
  t.max_duration_s = 0.5;
  const TruthTrace tr = model.simulate(t);
  EXPECT_THROW(resample(tr, 2001.0), std::invalid_argument);
  EXPECT_THROW(resample(tr, 0.0), std::invalid_argument);
  EXPECT_THROW(resample(tr, -5.0), std::invalid_argument);
}

}  // namespace
}  // namespace gyrorig::sim
