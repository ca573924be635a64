// The advisor end to end: the prediction against Monte Carlo at the confirmed designs, the
// design space with no feasible point, and the same result on any number of threads.
#include "gyrorig/design/advisor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "design_fixtures.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/design/report.hpp"

namespace gyrorig::design {
namespace {

using testing::quick_design;
using testing::read_test_design;

// The paper's full swing at zero rate, 5 or 20 passes of the static table: the budget of one
// recording against the spread of 60 seeds (an sd over 60 seeds is known to 9 %).
const std::string kPaperPasses =
    "design: {name: passes}\n"
    "base: paper_idg300.yaml\n"
    "set: {calibrate.zero_rate_scale: true, calibrate.bootstrap_replicates: 100}\n"
    "variables:\n"
    "  sensors.pot_static.trials: {min: 5, max: 20, step: 15}\n"
    "objective: {minimize: combined_uncertainty_pct}\n"
    "search:\n"
    "  global: {algorithm: GN_DIRECT_L, evaluations: 2}\n"
    "  local: {algorithm: LN_NELDERMEAD, evaluations: 1}\n"
    "confirm: {top: 1, seeds: 60}\n";

TEST(DesignAdvisor, PredictedUncertaintyAgreesWithMonteCarloWithin20Percent) {
  const DesignResult r = run_design(read_test_design(kPaperPasses));
  ASSERT_EQ(r.confirmed.size(), 1u);
  EXPECT_EQ(r.evaluations[r.optimum].values, std::vector<std::string>{"20"});
  for (const auto* c : {&r.confirmed.front(), &r.base}) {
    EXPECT_EQ(c->measured.ok, 60u);
    EXPECT_LE(std::abs(c->sd_deviation()), 0.2)
        << "predicted " << c->predicted_sd_pct << " % against " << c->measured.sd_pct << " %";
  }
  // Four times the passes: the measured spread about halves too.
  EXPECT_NEAR(r.confirmed.front().measured.sd_pct / r.base.measured.sd_pct, 0.5, 0.15);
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
