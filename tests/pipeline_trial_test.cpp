// One trial in memory (pipeline/src/trial.cpp, sensors_run.cpp): the same scene and seed give
// the same numbers whether the physics is fresh or shared and whatever thread runs it; seeds
// change the sensors only; the comparison with the truth is the arithmetic it says.
#include "gyrorig/pipeline/trial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <future>

namespace gyrorig::pipeline {
namespace {

scene::Scene paper(const std::string& file = "paper_idg300.yaml") {
  const auto dir = std::filesystem::path(scene::default_scene_path()).parent_path();
  return scene::load_scene((dir / file).string(), {"trial.max_duration_s=30"});
}

TrialOptions with_seed(std::uint64_t seed, const std::shared_ptr<const Physics>& physics) {
  TrialOptions o;
  o.physics = physics;
  o.sensor_seed = seed;
  o.calibration.seed = seed;
  o.calibration.bootstrap_replicates = 50;
  return o;
}

TEST(RunTrial, SharedPhysicsAndThreadsGiveTheSameNumbers) {
  const scene::Scene s = paper();
  const auto physics = simulate_physics(s);
  const TrialResult a = run_trial(s, with_seed(4, physics));
  auto later = std::async(std::launch::async, [&] { return run_trial(s, with_seed(4, physics)); });
  TrialOptions fresh = with_seed(4, nullptr);
  const TrialResult b = run_trial(s, fresh);
  const TrialResult c = later.get();
  for (const TrialResult* r : {&b, &c}) {
    ASSERT_EQ(r->calibration->gyros.size(), a.calibration->gyros.size());
    EXPECT_EQ(r->sensors.recording.V, a.sensors.recording.V);
    EXPECT_EQ(r->calibration->gyros[0].least_squares.value,
              a.calibration->gyros[0].least_squares.value);
    EXPECT_EQ(r->calibration->gyros[0].least_squares.ci95_hi,
              a.calibration->gyros[0].least_squares.ci95_hi);
  }
}

TEST(RunTrial, SeedsRedrawTheSensorsNotThePhysics) {
  const scene::Scene s = paper();
  const auto physics = simulate_physics(s);
  const TrialResult a = run_trial(s, with_seed(1, physics));
  const TrialResult b = run_trial(s, with_seed(2, physics));
  EXPECT_EQ(a.physics.get(), b.physics.get());
  EXPECT_NE(a.sensors.recording.V, b.sensors.recording.V);
  // The as-built sensitivity is the spec's, whatever the seed; the rest output carries the
  // seed's drift.
  EXPECT_EQ(a.sensors.gyro_truth[1].pivot_scale_V_per_dps,
            b.sensors.gyro_truth[1].pivot_scale_V_per_dps);
  EXPECT_NE(a.sensors.gyro_truth[1].rest_zero_rate_V, b.sensors.gyro_truth[1].rest_zero_rate_V);
}

TEST(RunTrial, WithoutCalibrationStopsAtTheSensors) {
  TrialOptions o;
  o.calibrate = false;
  const TrialResult r = run_trial(paper(), o);
  EXPECT_GT(r.sensors.recording.t_s.size(), 1000);
  EXPECT_FALSE(r.calibration.has_value());
  EXPECT_FALSE(r.comparison.has_value());
}

// compare_with_truth on a made-up calibration: errors, relative errors and coverage by hand.
// The XR board turned to face the other way along the pivot (its +x against theta's): the
// recording says pivot_axis_sign -1, so the chip's scale is reported positive with its own
// (normal) polarity, and the truth it is compared with is the chip's too.
TEST(RunTrial, AReversedMountingReportsTheChipsOwnScaleAndPolarity) {
  const auto dir = std::filesystem::path(scene::default_scene_path()).parent_path();
  const auto file = (dir / "paper_idg300_xr.yaml").string();
  const scene::Scene fwd = scene::load_scene(file, {"trial.max_duration_s=30"});
  const scene::Scene rev =
      scene::load_scene(file, {"trial.max_duration_s=30", "rig.imu.mounting_rpy_deg=[-90, 0, 90]"});
  const TrialResult a = run_trial(fwd, with_seed(3, nullptr));
  const TrialResult b = run_trial(rev, with_seed(3, nullptr));
  const auto& ga = a.calibration->gyros.at(0);
  const auto& gb = b.calibration->gyros.at(0);
  EXPECT_EQ(ga.pivot_axis_sign, 1);
  EXPECT_EQ(gb.pivot_axis_sign, -1);
  EXPECT_GT(gb.least_squares.value, 0.0);
  EXPECT_LT(gb.least_squares.ci95_lo, gb.least_squares.ci95_hi);
  EXPECT_EQ(core::to_string(gb.verdict.polarity), "normal");
  // The same chip on the same swing: the same scale within the two seeds' noise (0.5 %).
  EXPECT_NEAR(gb.least_squares.value, ga.least_squares.value, 0.005 * ga.least_squares.value);
  const auto& cb = b.comparison->channels.at(0);
  EXPECT_GT(cb.truth_scale_V_per_dps, 0.0);
  EXPECT_LT(std::abs(cb.method("least_squares")->relative_error_pct), 1.0);
}

TEST(RunTrial, TheAnharmonicSelfCalibrationFindsKcWithNoReference) {
  // The paper's rig, 30 s of swing from 40 deg: Kc from the gyro alone within 0.3 % (its
  // rms over seeds on this rig is 0.08 % with the bend taken off, docs/calibrate.md), with the
  // direction least squares gives; released at 8 deg it is absent with its reason and the
  // other methods are as before.
  const scene::Scene s = paper();
  const TrialResult r = run_trial(s, with_seed(2, nullptr));
  const auto& c = r.comparison->channels.at(0);
  const MethodComparison* a = c.method("anharmonic");
  ASSERT_NE(a, nullptr) << r.calibration->gyros.at(0).anharmonic_fit.absent_reason;
  EXPECT_LT(std::abs(a->relative_error_pct), 0.3);
  EXPECT_GT(r.calibration->gyros.at(0).anharmonic_fit.amplitude_max_deg, 30.0);
  const auto dir = std::filesystem::path(scene::default_scene_path()).parent_path();
  const scene::Scene small = scene::load_scene((dir / "paper_idg300.yaml").string(),
                                               {"trial.max_duration_s=30", "trial.release_deg=-8"});
  const TrialResult b = run_trial(small, with_seed(2, nullptr));
  const auto& g = b.calibration->gyros.at(0);
  EXPECT_TRUE(std::isnan(g.anharmonic.value));
  // The fit converges from its far start (steps halved) and says what is wrong: the swing.
  EXPECT_NE(g.anharmonic_fit.absent_reason.find("below 10.0 deg"), std::string::npos)
      << g.anharmonic_fit.absent_reason;
  EXPECT_EQ(b.comparison->channels.at(0).method("anharmonic"), nullptr);
  EXPECT_TRUE(std::isfinite(g.least_squares.value));
}

TEST(RunTrial, TheAnharmonicBendCorrectionBorrowsNothingOfThePotsSlope) {
  // At zero rate the cubic's bend comes off the gyro's output before the anharmonic fit, in
  // its shape beta = k3 / k1^3, which a pot slope off by 1 % leaves alone while every Kc
  // against the pot moves by 1 %. The same recording calibrated with the static table's
  // angles 1 % wide: least squares moves by exactly the 1 % (1e-15 measured: the swing's
  // window and the cubic's samples do not move), beta by rounding (4e-13) and the anharmonic
  // Kc by its Gauss-Newton stop (2.6e-10; bounded at 1e-8 as the digital-gyro tests bound it).
  const TrialResult r = run_trial(paper(), with_seed(2, nullptr));
  calib::CalibrationInput wide = r.inputs->input;
  ASSERT_TRUE(wide.pot_static.has_value());
  for (double& a : wide.pot_static->angle_deg) a *= 1.01;
  for (double& a : wide.pot_static->reference_angle_deg) a *= 1.01;
  calib::CalibrationOptions o = with_seed(2, nullptr).calibration;
  const auto& g = r.calibration->gyros.at(0);
  const calib::CalibrationResult w = calib::calibrate(wide, o);
  const auto& gw = w.gyros.at(0);
  ASSERT_TRUE(g.anharmonic_fit.bend_corrected && gw.anharmonic_fit.bend_corrected);
  EXPECT_NEAR(gw.least_squares.value / g.least_squares.value, 1.0 / 1.01, 1e-12);
  EXPECT_NEAR(gw.anharmonic_fit.bend_beta_per_V2 / g.anharmonic_fit.bend_beta_per_V2, 1.0, 1e-10);
  EXPECT_NEAR(gw.anharmonic.value / g.anharmonic.value, 1.0, 1e-8);
  // The IDG-300's bend (1 % of full scale) read the Kc high; the correction takes it off.
  EXPECT_LT(g.anharmonic_fit.bend_shift_rel, -5e-4);
  EXPECT_GT(g.anharmonic_fit.bend_rel_std, 0.0);
  EXPECT_GT(g.anharmonic.std_error, g.anharmonic_fit.kc_std_error_V_per_dps);
  // With the line's slope asked for, nothing is taken off: the fit the shift was measured on.
  o.zero_rate_scale = false;
  const calib::CalibrationResult l = calib::calibrate(r.inputs->input, o);
  const auto& line = l.gyros.at(0);
  EXPECT_FALSE(line.anharmonic_fit.bend_corrected);
  EXPECT_NEAR(line.anharmonic.value / g.anharmonic.value,
              1.0 / (1.0 + g.anharmonic_fit.bend_shift_rel), 1e-12);
}

TEST(CompareWithTruth, IsTheArithmeticItNames) {
  io::GyroTruth t;
  t.name = "g";
  t.pivot_scale_V_per_dps = -0.0008;
  t.rest_zero_rate_V = 1.25;
  calib::CalibrationResult r;
  calib::GyroCalibration g;
  g.name = "g";
  g.least_squares.value = -0.00082;
  g.least_squares.ci95_lo = -0.00083;
  g.least_squares.ci95_hi = -0.00081;  // excludes the truth
  g.histogram_mode.value = -0.0008;
  g.histogram_mode.ci95_lo = -0.00081;
  g.histogram_mode.ci95_hi = -0.00079;  // holds it
  g.zero_bias_V.value = 1.2503;
  g.verdict.verdict = core::Verdict::kOutOfSpec;
  g.verdict.polarity = core::Polarity::kInverted;
  r.gyros.push_back(g);
  const TruthComparison c = compare_with_truth({t}, r);
  const ChannelComparison& ch = *c.channel("g");
  EXPECT_NEAR(ch.method("least_squares")->error_V_per_dps, -0.00002, 1e-18);
  EXPECT_NEAR(ch.method("least_squares")->relative_error_pct, 2.5, 1e-12);
  EXPECT_FALSE(ch.method("least_squares")->covers);
  EXPECT_TRUE(ch.method("histogram_mode")->covers);
  EXPECT_NEAR(ch.zero_bias_error_V, 0.0003, 1e-15);
  EXPECT_EQ(ch.verdict, core::Verdict::kOutOfSpec);
  EXPECT_EQ(ch.polarity, core::Polarity::kInverted);
  EXPECT_EQ(c.channel("other"), nullptr);
  // An absent anharmonic Kc (NaN, the default) has no row: no NaN error, no miss counted.
  EXPECT_EQ(ch.method("anharmonic"), nullptr);
  r.gyros[0].anharmonic.value = -0.0008008;
  r.gyros[0].anharmonic.ci95_lo = -0.000802;
  r.gyros[0].anharmonic.ci95_hi = -0.000799;
  const MethodComparison* a = compare_with_truth({t}, r).channel("g")->method("anharmonic");
  ASSERT_NE(a, nullptr);
  EXPECT_NEAR(a->relative_error_pct, 0.1, 1e-9);
  EXPECT_TRUE(a->covers);
  t.name = "not g";
  EXPECT_THROW(compare_with_truth({t}, r), std::logic_error);
}

}  // namespace
}  // namespace gyrorig::pipeline
