// The prediction of one design: the recording's budget, the derived quantities, the
// constraints and the cache of what was evaluated.
#include "gyrorig/design/model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "design_fixtures.hpp"
#include "gyrorig/sweep/engine.hpp"

namespace gyrorig::design {
namespace {

using testing::quick_design;
using testing::read_test_design;

TEST(DesignModel, PredictsTheBudgetOfTheDesignsOneRecording) {
  Model m(read_test_design(quick_design()));
  const Evaluation e = m.evaluate({7.2}, "global");
  ASSERT_TRUE(e.ok) << e.reason;
  EXPECT_EQ(e.values, std::vector<std::string>{"7"});
  // The same case as the sweep engine runs it (the design's keys, the file's seed, case 0) for
  // the reference scale, and the same with the protractor exact for every other line.
  const auto budget = [&](const sweep::SweepSpec& s) {
    return sweep::run_case_trial(sweep::SweepPlan(s), 0)
        .calibration->gyros.front()
        .uncertainty_budget;
  };
  const auto real = budget(design_sweep(m.spec(), {"7"}, 1));
  const auto exact = budget(exact_table_sweep(m.spec(), {"7"}));
  double sum2 = 0.0;
  for (std::size_t i = 0; i < real.lines.size(); ++i) {
    const auto& line = real.lines[i].source == "reference_scale" ? real.lines[i] : exact.lines[i];
    sum2 += std::pow(line.contribution_V_per_dps, 2);
  }
  EXPECT_DOUBLE_EQ(e.quantity(Quantity::kCombinedUncertaintyPct),
                   100.0 * std::sqrt(sum2) / std::abs(real.kc_V_per_dps));
  // The exact table's own reference_scale line is a rounding's, far below the design's.
  EXPECT_LT(exact.lines[5].contribution_V_per_dps, 0.05 * real.lines[5].contribution_V_per_dps);
  EXPECT_EQ(e.budget.dominant, "reference_scale");  // the protractor's 0.25 deg
  // Kc at zero rate (the default) carries no bend: the expected rms error is u_c.
  EXPECT_EQ(e.bias_pct, 0.0);
  EXPECT_DOUBLE_EQ(e.quantity(Quantity::kExpectedRmsErrorPct),
                   e.quantity(Quantity::kCombinedUncertaintyPct));
  // The line's slope: its bend is a bias beside u_c, and the rms their quadrature sum.
  std::string line_text = quick_design();
  const std::string set = "set:\n";
  line_text.insert(line_text.find(set) + set.size(), "  calibrate.zero_rate_scale: false\n");
  Model line(read_test_design(line_text));
  const Evaluation el = line.evaluate({7.2}, "global");
  ASSERT_TRUE(el.ok) << el.reason;
  EXPECT_GT(el.bias_pct, 0.0);
  EXPECT_DOUBLE_EQ(el.quantity(Quantity::kExpectedRmsErrorPct),
                   std::hypot(el.quantity(Quantity::kCombinedUncertaintyPct), el.bias_pct));
}

TEST(DesignModel, TheDerivedQuantitiesComeFromTheTrial) {
  Model m(read_test_design(quick_design()));
  const Evaluation e = m.evaluate({4}, "global");
  ASSERT_TRUE(e.ok) << e.reason;
  const sweep::SweepPlan plan(design_sweep(m.spec(), {"4"}, 1));
  const auto t = sweep::run_case_trial(plan, 0);
  const auto row = sweep::case_result(plan.case_id(0), t);
  EXPECT_DOUBLE_EQ(e.quantity(Quantity::kSwingS), row.swing_s);
  EXPECT_DOUBLE_EQ(e.quantity(Quantity::kPeakRateFraction), row.peak_rate_dps / 500.0);
  // 9 angles x 4 passes x 2 s held, the 5 s rest, the swing.
  EXPECT_DOUBLE_EQ(e.quantity(Quantity::kTimeOnRigS), 9 * 4 * 2.0 + 5.0 + row.swing_s);
  EXPECT_DOUBLE_EQ(e.quantity(Quantity::kArmMassKg), t.physics->constants.mass_kg);
}

TEST(DesignModel, MoreStaticPassesPredictASmallerUncertainty) {
  Model m(read_test_design(quick_design()));
  const double u3 = m.evaluate({3}, "global").quantity(Quantity::kCombinedUncertaintyPct);
  const double u12 = m.evaluate({12}, "global").quantity(Quantity::kCombinedUncertaintyPct);
  // The reference scale's line goes as 1 / sqrt(passes): 4 times the passes, about half.
  EXPECT_NEAR(u12 / u3, 0.5, 0.15);
}

TEST(DesignModel, ADesignAskedForAgainIsNotSimulatedAgain) {
  Model m(read_test_design(quick_design()));
  const Evaluation a = m.evaluate({5.0}, "global");
  const Evaluation b = m.evaluate({5.3}, "local");  // snaps onto 5
  EXPECT_EQ(m.trials(), 2u);  // the design's recording and its exact-table twin
  EXPECT_EQ(m.simulations(), 1u);
  ASSERT_EQ(m.evaluations().size(), 2u);
  EXPECT_EQ(b.phase, "local");
  EXPECT_EQ(b.index, 1u);
  EXPECT_EQ(a.objective, b.objective);
  m.evaluate({6.0}, "global");  // other recordings, the same rig: no new physics
  EXPECT_EQ(m.trials(), 4u);
  EXPECT_EQ(m.simulations(), 1u);
}

TEST(DesignModel, ConstraintsGiveMarginsAndRankInfeasibleDesignsLast) {
  // At most 100 s on the rig: 9 x 3 x 2 s + 5 s + the 20 s swing holds, 9 x 12 x 2 s does not.
  Model m(read_test_design(quick_design("constraints:\n  time_on_rig_s: {max: 100}\n")));
  const Evaluation ok = m.evaluate({3}, "global");
  const Evaluation no = m.evaluate({12}, "global");
  ASSERT_TRUE(ok.ok && no.ok);
  EXPECT_TRUE(ok.feasible);
  EXPECT_DOUBLE_EQ(ok.margins[0], 100.0 - ok.quantity(Quantity::kTimeOnRigS));
  EXPECT_FALSE(no.feasible);
  EXPECT_DOUBLE_EQ(no.violation, (no.quantity(Quantity::kTimeOnRigS) - 100.0) / 100.0);
  // Though 12 passes predict the smaller uncertainty, the search sees it as the worse design.
  EXPECT_LT(no.objective, ok.objective);
  EXPECT_GT(no.penalised(), ok.penalised());
}

TEST(DesignModel, TheTimeWeightAddsToTheObjective) {
  std::string text = quick_design();
  text.replace(text.find("combined_uncertainty_pct}"), 25,
               "combined_uncertainty_pct, time_on_rig_weight_pct_per_s: 0.001}");
  Model m(read_test_design(text));
  const Evaluation e = m.evaluate({3}, "global");
  EXPECT_DOUBLE_EQ(e.objective, e.quantity(Quantity::kCombinedUncertaintyPct) +
                                    0.001 * e.quantity(Quantity::kTimeOnRigS));
}

TEST(DesignModel, ABaseWithoutTheVariablesIsTheSceneWithTheSetKeys) {
  Model m(read_test_design(quick_design()));
  const Evaluation b = m.evaluate_base();
  ASSERT_TRUE(b.ok) << b.reason;
  EXPECT_EQ(b.phase, "base");
  EXPECT_TRUE(b.values.empty());
  // The scene's own 5 passes.
  EXPECT_DOUBLE_EQ(b.quantity(Quantity::kTimeOnRigS),
                   9 * 5 * 2.0 + 5.0 + b.quantity(Quantity::kSwingS));
}

// The release angle against the static table's angles, -40 ... 40 deg on the paper scene: a
// swing released beyond them reads the pot through its fit extrapolated (calibrate's note), a
// bias no budget line carries, which a constraint on swing_beyond_table_deg keeps out.
TEST(DesignModel, TheSwingBeyondTheTableIsAQuantityAConstraintMayName) {
  Model m(
      read_test_design("design: {name: beyond}\n"
                       "base: paper_idg300.yaml\n"
                       "set: {trial.max_duration_s: 20, calibrate.bootstrap_replicates: 50}\n"
                       "variables:\n"
                       "  trial.release_deg: {min: -60, max: -30, step: 10}\n"
                       "  sensors.pot_static.angle_min_deg: {min: -60, max: -40, step: 10}\n"
                       "  sensors.pot_static.angle_max_deg: {min: 40, max: 60, step: 10}\n"
                       "constraints:\n"
                       "  swing_beyond_table_deg: {max: 1}\n"
                       "objective: {minimize: combined_uncertainty_pct}\n"
                       "search:\n"
                       "  global: {algorithm: GN_DIRECT_L, evaluations: 6}\n"
                       "  local: {algorithm: LN_NELDERMEAD, evaluations: 4}\n"));
  const auto beyond = [&](std::vector<double> x) {
    const Evaluation& e = m.evaluate(x, "global");
    EXPECT_TRUE(e.ok) << e.reason;
    return std::pair{e.quantity(Quantity::kSwingBeyondTableDeg), e.feasible};
  };
  // Released 10 deg past the table's -40: the pot's angle there, less the table's edge.
  const auto [past, past_ok] = beyond({-50, -40, 40});
  EXPECT_NEAR(past, 10.0, 0.5);
  EXPECT_FALSE(past_ok);
  // The table widened to +-50 deg covers the same swing (its first half swing too).
  const auto [covered, covered_ok] = beyond({-50, -50, 50});
  EXPECT_LT(covered, 1.0);
  EXPECT_TRUE(covered_ok);
  // A release at the table's edge stays within it.
  EXPECT_LT(beyond({-40, -40, 40}).first, 1.0);
  // Widened on one side only, the first half swing still passes +40 deg.
  EXPECT_GT(beyond({-50, -50, 40}).first, 5.0);
}

}  // namespace
}  // namespace gyrorig::design
