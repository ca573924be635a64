// The advisor end to end: the prediction against Monte Carlo at the confirmed designs, the
// design space with no feasible point, and the same result on any number of threads.
#include "gyrorig/design/advisor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "design_fixtures.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/design/report.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::design {
namespace {

using testing::quick_design;
using testing::read_test_design;

// The paper's full swing from -50 deg at zero rate, 5 or 28 passes of the static table: the
// prediction against the spread of 100 seeds (an sd over 100 seeds is known to 7 %). At 28
// passes the one recording's budget alone says 0.076 %, 25 % above the spread: its swing lines
// count the static table's error again (model.hpp).
const std::string kPaperPasses =
    "design: {name: passes}\n"
    "base: paper_idg300.yaml\n"
    "set: {calibrate.zero_rate_scale: true, trial.release_deg: -50}\n"
    "variables:\n"
    "  sensors.pot_static.trials: {min: 5, max: 28, step: 23}\n"
    "objective: {minimize: combined_uncertainty_pct}\n"
    "search:\n"
    "  global: {algorithm: GN_DIRECT_L, evaluations: 2}\n"
    "  local: {algorithm: LN_NELDERMEAD, evaluations: 1}\n"
    "confirm: {top: 1, seeds: 100}\n";

TEST(DesignAdvisor, PredictedUncertaintyAgreesWithMonteCarloWithin20Percent) {
  const DesignResult r = run_design(read_test_design(kPaperPasses));
  ASSERT_EQ(r.confirmed.size(), 1u);
  EXPECT_EQ(r.evaluations[r.optimum].values, std::vector<std::string>{"28"});
  const Confirmation& best = r.confirmed.front();
  EXPECT_EQ(best.measured.ok, 100u);
  EXPECT_LE(std::abs(best.sd_deviation()), 0.2)
      << "predicted " << best.predicted_sd_pct << " % against " << best.measured.sd_pct << " %";
  // The base's 5 passes are predicted low (0.128 % against 0.165 %): the static table's line of
  // one 45-hold table, known to fall short of its spread (docs/design.md, "The prediction").
  EXPECT_LT(r.base.predicted_sd_pct, r.base.measured.sd_pct);
  // 5.6 times the passes: the measured spread falls as 1 / sqrt(passes) too.
  EXPECT_NEAR(r.confirmed.front().measured.sd_pct / r.base.measured.sd_pct, std::sqrt(5.0 / 28.0),
              0.1);
}

// The line's bend predicted from the physics (the gyro's cubic over the recorded swing) is the
// mean error Monte Carlo measures; the recording's own cubic fit said 0.21 % on this seed, over
// 3 standard errors of 60 seeds above it.
TEST(DesignAdvisor, TheLinesPredictedBiasIsTheMonteCarloMeanError) {
  std::string text = kPaperPasses;
  text.replace(text.find("calibrate.zero_rate_scale: true, "), 33, "");
  const DesignSpec spec = read_test_design(text);
  Model m(spec);
  const Evaluation base = m.evaluate_base();
  ASSERT_TRUE(base.ok) << base.reason;
  const sweep::SweepPlan plan(design_sweep(spec, {}, 60));
  const Measured mc = measured_errors(sweep::run_sweep(plan).cases, spec.channel);
  ASSERT_EQ(mc.ok, 60u);
  EXPECT_NEAR(base.bias_pct, mc.mean_err_pct, 2.5 * mc.sd_pct / std::sqrt(60.0))
      << "predicted bias " << base.bias_pct << " %, measured mean error " << mc.mean_err_pct
      << " % (sd " << mc.sd_pct << " %)";
}

// scenes/designs/encoder.yaml with fast settings: a 40 s swing, 100 bootstrap replicates, a
// shorter search, 2 designs and the base confirmed on 60 seeds.
std::string fast_encoder_design() {
  std::string text = testing::read_text(testing::design_scenes_dir() / "designs" / "encoder.yaml");
  const auto swap = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  swap("variables:\n",
       "set: {trial.max_duration_s: 40, calibrate.bootstrap_replicates: 100}\nvariables:\n");
  swap("evaluations: 40", "evaluations: 12");
  swap("evaluations: 20", "evaluations: 6");
  swap("confirm: {top: 3, seeds: 100}", "confirm: {top: 2, seeds: 60}");
  return text;
}

// Against the encoder the eccentricity's phase and the clock's drift are the scene's, the same
// on every seed: Monte Carlo sees them in its mean error, not its spread, so the prediction is
// judged by the rms (bias and every line) and by the spread of the lines a seed moves.
TEST(DesignAdvisor, AnEncoderDesignsPredictedRmsAgreesWithMonteCarloWithin20Percent) {
  const DesignSpec spec = design::read_design_text(fast_encoder_design(), "encoder.yaml",
                                                   testing::design_scenes_dir() / "designs");
  ASSERT_TRUE(spec.encoder_reference);
  const DesignResult r = run_design(spec);
  std::vector<Confirmation> all = r.confirmed;
  all.push_back(r.base);
  for (const Confirmation& c : all) {
    EXPECT_EQ(c.measured.ok, 60u);
    EXPECT_LE(std::abs(c.rms_deviation()), 0.2)
        << "predicted rms " << c.predicted_rms_pct << " % against " << c.measured.rms_pct << " %";
    EXPECT_LT(c.predicted_spread_pct, c.predicted_sd_pct);
  }
  // The base's u_c against its spread alone would not be like with like: the eccentricity's
  // and the clock's lines are much of it and no seed moves them, so that comparison fails the
  // 20 % the rms passes above (u_c 1.49 times the spread at zero rate, the default).
  EXPECT_GT(r.base.sd_deviation(), 0.2) << r.base.predicted_sd_pct << " " << r.base.measured.sd_pct
                                        << " spread " << r.base.predicted_spread_pct;
}

TEST(DesignAdvisor, ProfilesAndSensitivityGoThroughTheOptimum) {
  const DesignResult r = run_design(read_test_design(quick_design()));
  const Evaluation& best = r.evaluations[r.optimum];
  EXPECT_EQ(best.values, std::vector<std::string>{"12"});  // the most passes the bounds allow
  ASSERT_EQ(r.profiles.size(), 1u);
  double lowest = INFINITY;
  for (std::size_t k : r.profiles[0].evaluations)
    lowest = std::min(lowest, r.evaluations[k].objective);
  EXPECT_EQ(lowest, best.objective);
  // One pass fewer costs: the slope at the upper bound is one-sided and negative.
  EXPECT_LT(r.sensitivity[0], 0.0);
  EXPECT_EQ(r.confirmed.size(), 2u);
  EXPECT_EQ(r.confirmed.front().evaluation, r.optimum);
}

// A search held to two evaluations stops at the middle of the passes; the profile through it
// reaches 12, which becomes the optimum, the profiles drawn again through it.
TEST(DesignAdvisor, ABetterDesignAProfileFindsIsTheOptimum) {
  std::string text = quick_design();
  for (const char* n : {"evaluations: 6", "evaluations: 4"})
    text.replace(text.find(n), std::string(n).size(), "evaluations: 1");
  const DesignResult r = run_design(read_test_design(text));
  EXPECT_NE(r.evaluations[0].values, std::vector<std::string>{"12"});  // the search's point
  double lowest = INFINITY;
  for (const auto& e : r.evaluations)
    if (e.feasible && e.phase != "base") lowest = std::min(lowest, e.objective);
  EXPECT_EQ(r.evaluations[r.optimum].values, std::vector<std::string>{"12"});
  EXPECT_EQ(r.evaluations[r.optimum].objective, lowest);
  EXPECT_EQ(r.confirmed.front().evaluation, r.optimum);
  // The last slope is taken at 12, one-sided at the bound: 12, then one step below it.
  std::vector<std::vector<std::string>> slope;
  for (const auto& e : r.evaluations)
    if (e.phase == "sensitivity") slope.push_back(e.values);
  ASSERT_GE(slope.size(), 2u);
  EXPECT_EQ(slope[slope.size() - 2], std::vector<std::string>{"12"});
  EXPECT_EQ(slope.back(), std::vector<std::string>{"11"});
}

TEST(DesignAdvisor, NoFeasibleDesignNamesTheConstraintItsFileLine) {
  // 9 angles x 3 passes x 2 s alone exceed a minute on the rig.
  const DesignSpec s = read_test_design(quick_design("constraints:\n  time_on_rig_s: {max: 60}\n"));
  try {
    run_design(s);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("d.yaml:9: constraints.time_on_rig_s: no feasible design"),
              std::string::npos)
        << e.what();
  }
}

TEST(DesignAdvisor, TheResultIsTheSameOnOneOrTwoThreads) {
  const DesignSpec s = read_test_design(quick_design());
  AdvisorOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const DesignResult a = run_design(s, one), b = run_design(s, two);
  EXPECT_EQ(design_json(a), design_json(b));
  EXPECT_EQ(design_csv(a), design_csv(b));
}

}  // namespace
}  // namespace gyrorig::design
