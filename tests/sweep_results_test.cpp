// The text of results.csv, summary.csv and the table (sweep/src/results_csv.cpp, summary.cpp,
// report_text.cpp) on hand-made cases whose statistics are worked out below.
#include "gyrorig/sweep/results.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gyrorig::sweep {
namespace {

SweepPlan plan_of(bool minimize = true) {
  SweepSpec s;
  Distribution d;
  d.values = {"1", "2"};
  s.grid = {{"rig.k", 1, d}};
  s.seeds = 3;
  s.channels = {"g"};
  s.objective.column = "g.least_squares.scale_err_pct";
  s.objective.minimize = minimize;
  return SweepPlan(s);
}

// A case whose least-squares estimate errs by err_pct of the truth 0.002, interval half width
// 1 % of it; the other methods twice the error.
CaseResult ok_case(std::size_t index, double err_pct, bool covers) {
  CaseResult c;
  c.id = {index, index / 3, index % 3};
  c.status = core::TrialStatus::kOk;
  c.omega_n_rad_s = 4.78;
  c.zeta = 0.0088;
  c.swing_s = 70.0;
  c.peak_rate_dps = 150.0;
  pipeline::ChannelComparison ch;
  ch.channel = "g";
  ch.truth_scale_V_per_dps = 0.002;
  ch.zero_bias_error_V = 1e-4;
  for (const auto& m : calibration_methods()) {
    pipeline::MethodComparison mc;
    mc.method = m;
    const double e = m == "least_squares" ? err_pct : 2 * err_pct;
    mc.relative_error_pct = e;
    mc.scale_V_per_dps = 0.002 * (1 + e / 100);
    mc.ci95_lo_V_per_dps = mc.scale_V_per_dps - 0.00002;
    mc.ci95_hi_V_per_dps = mc.scale_V_per_dps + 0.00002;
    mc.covers = covers;
    ch.methods.push_back(mc);
  }
  c.channels = {ch};
  return c;
}

std::vector<CaseResult> cases() {
  // Point 0: LS errors +1, -2, +3 % (|err| mean 2); point 1: 0.5, -0.5 and a failure.
  std::vector<CaseResult> c = {ok_case(0, 1, true), ok_case(1, -2, true), ok_case(2, 3, false),
                               ok_case(3, 0.5, true), ok_case(4, -0.5, true)};
  CaseResult f;
  f.id = {5, 1, 2};
  f.status = core::TrialStatus::kFailed;
  f.reason = "rig.k: out of range, \"badly\"";
  c.push_back(f);
  return c;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(Results, EncoderMethodsFollowTheChannelsOwnAndAreFoundByName) {
  CaseResult c = ok_case(0, 1, true);
  for (const auto& m : calibration_methods()) {
    pipeline::MethodComparison mc;
    mc.method = m;
    mc.relative_error_pct = m == "least_squares" ? 0.01 : 0.02;
    mc.scale_V_per_dps = 0.002 * (1 + mc.relative_error_pct / 100);
    c.channels[0].encoder_methods.push_back(mc);
  }
  const auto cols = metric_columns({"g"}, true);
  const auto m = case_metrics(c, {"g"}, true);
  ASSERT_EQ(cols.size(), m.size());
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  ASSERT_LT(at("g.encoder.least_squares.scale_err_pct"), cols.size());
  EXPECT_DOUBLE_EQ(m[at("g.encoder.least_squares.scale_err_pct")], 0.01);
  EXPECT_DOUBLE_EQ(m[at("g.least_squares.scale_err_pct")], 1.0);  // the pot's, as before
  EXPECT_EQ(m[at("g.encoder.least_squares.covers")], 0.0);
  // After every method against the pot, before the channel's truth.
  EXPECT_LT(at("g.anharmonic.covers"), at("g.encoder.histogram_mode.scale_V_per_dps"));
  EXPECT_LT(at("g.encoder.anharmonic.covers"), at("g.truth_scale_V_per_dps"));
  // A case with no encoder leaves those columns empty; without the flag they are not there.
  const auto none = case_metrics(ok_case(0, 1, true), {"g"}, true);
  EXPECT_TRUE(std::isnan(none[at("g.encoder.least_squares.scale_err_pct")]));
  EXPECT_EQ(case_metrics(c, {"g"}).size(), metric_columns({"g"}).size());
  EXPECT_EQ(find_method(&c.channels[0], "encoder.integrated")->relative_error_pct, 0.02);
  EXPECT_EQ(find_method(&c.channels[0], "encoder.nothing"), nullptr);
  // Least squares over every reference at once follows the encoder's methods.
  EXPECT_LT(at("g.encoder.anharmonic.covers"), at("g.all_references.least_squares.scale_err_pct"));
  EXPECT_LT(at("g.all_references.least_squares.covers"), at("g.truth_scale_V_per_dps"));
  EXPECT_TRUE(std::isnan(m[at("g.all_references.least_squares.scale_err_pct")]));
  pipeline::MethodComparison all;
  all.method = "least_squares";
  all.relative_error_pct = 0.005;
  all.covers = true;
  c.channels[0].all_references_methods.push_back(all);
  const auto with_all = case_metrics(c, {"g"}, true);
  EXPECT_DOUBLE_EQ(with_all[at("g.all_references.least_squares.scale_err_pct")], 0.005);
  EXPECT_EQ(with_all[at("g.all_references.least_squares.covers")], 1.0);
  EXPECT_EQ(find_method(&c.channels[0], "all_references.least_squares"),
            &c.channels[0].all_references_methods[0]);
  EXPECT_EQ(find_method(&c.channels[0], "all_references.integrated"), nullptr);
}

TEST(Results, OneRowPerCaseWithItsMetrics) {
  const SweepPlan plan = plan_of();
  const std::string csv = results_csv(plan, cases());
  std::stringstream ss(csv);
  std::string header, row0;
  std::getline(ss, header);
  std::getline(ss, row0);
  const auto h = split(header);
  EXPECT_EQ(h[0], "case");
  EXPECT_EQ(h[3], "rig.k");
  EXPECT_EQ(h[4], "omega_n_rad_s");
  EXPECT_EQ(h.back(), "reason");
  EXPECT_EQ(h.size(), 3 + 1 + 4 + 5 * 4 + 2 + 2u);  // five methods, anharmonic the last
  const auto r = split(row0);
  ASSERT_EQ(r.size(), h.size());
  const auto col = [&](const std::string& name) {
    return r[static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin())];
  };
  EXPECT_EQ(col("rig.k"), "1");
  EXPECT_EQ(col("zeta"), "0.0088");
  EXPECT_EQ(col("g.least_squares.scale_err_pct"), "1");
  EXPECT_EQ(col("g.least_squares.covers"), "1");
  EXPECT_EQ(col("g.integrated.scale_err_pct"), "2");
  // Width: 2 x 0.00002 over 0.002 is 2 %, up to the rounding of the subtraction.
  EXPECT_NEAR(std::stod(col("g.least_squares.ci95_width_pct")), 2.0, 1e-9);
  EXPECT_NEAR(std::stod(col("g.zero_bias_err_mV")), 0.1, 1e-15);
  EXPECT_EQ(col("status"), "ok");
  EXPECT_EQ(col("g.anharmonic.scale_err_pct"), "2");
  // The failure: empty metrics, its reason quoted (it holds a comma and quotes).
  EXPECT_NE(csv.find(",,failed,\"rig.k: out of range, \"\"badly\"\"\"\n"), std::string::npos);
}

TEST(Results, AnAbsentAnharmonicLeavesItsCellsEmpty) {
  // Without a row of its own (calibrate could not estimate it), its four cells are empty and
  // the other methods' are filled: never an error of NaN or a coverage of 0.
  std::vector<CaseResult> c = {ok_case(0, 1, true)};
  auto& methods = c[0].channels[0].methods;
  methods.erase(std::remove_if(methods.begin(), methods.end(),
                               [](const auto& m) { return m.method == "anharmonic"; }),
                methods.end());
  const std::string csv = results_csv(plan_of(), c);
  std::stringstream ss(csv);
  std::string header, row0;
  std::getline(ss, header);
  std::getline(ss, row0);
  const auto h = split(header), r = split(row0);
  ASSERT_EQ(r.size(), h.size());
  const auto col = [&](const std::string& name) {
    return r[static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin())];
  };
  for (const char* q : {"scale_V_per_dps", "scale_err_pct", "ci95_width_pct", "covers"}) {
    EXPECT_EQ(col(std::string("g.anharmonic.") + q), "") << q;
  }
  EXPECT_EQ(col("g.least_squares.scale_err_pct"), "1");
}

TEST(Summary, StatisticsOverEachPointsSeeds) {
  const SweepPlan plan = plan_of();
  const auto ranked = summarize(plan, cases());
  ASSERT_EQ(ranked.size(), 2u);
  // Point 1's mean |err| 0.5 beats point 0's 2.
  EXPECT_EQ(ranked[0].point, 1u);
  EXPECT_EQ(ranked[0].rank, 1u);
  EXPECT_EQ(ranked[0].ok, 2u);
  EXPECT_EQ(ranked[0].failed, 1u);
  EXPECT_DOUBLE_EQ(ranked[0].objective, 0.5);
  const auto cols = summary_stat_columns({"g"});
  const auto stat = [&](const PointSummary& p, const std::string& name) {
    return p
        .stats[static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin())];
  };
  const PointSummary& p0 = ranked[1];
  EXPECT_DOUBLE_EQ(p0.objective, 2.0);
  // |err| = 1, 2, 3: mean 2, sd 1, p95 between the 2nd and 3rd by 0.9: 2.9; signed mean 2/3.
  EXPECT_DOUBLE_EQ(stat(p0, "g.least_squares.abs_scale_err_pct_mean"), 2.0);
  EXPECT_DOUBLE_EQ(stat(p0, "g.least_squares.abs_scale_err_pct_sd"), 1.0);
  EXPECT_DOUBLE_EQ(stat(p0, "g.least_squares.abs_scale_err_pct_p95"), 2.9);
  EXPECT_DOUBLE_EQ(stat(p0, "g.least_squares.scale_err_pct_mean"), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(stat(p0, "g.least_squares.coverage"), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(stat(p0, "g.histogram_mode.abs_scale_err_pct_mean"), 4.0);
  EXPECT_NEAR(stat(p0, "g.least_squares.ci95_width_pct_mean"), 2.0, 1e-9);
  // Maximizing turns the order round.
  EXPECT_EQ(summarize(plan_of(false), cases())[0].point, 0u);
}

TEST(Summary, CsvAndTableNameTheObjective) {
  const SweepPlan plan = plan_of();
  const auto ranked = summarize(plan, cases());
  const std::string csv = summary_csv(plan, ranked);
  EXPECT_EQ(
      csv.substr(0, csv.find('\n'))
          .rfind("rank,point,rig.k,cases_ok,cases_failed,mean_abs(g.least_squares.scale_err_pct),"
                 "objective_ci95_lo,objective_ci95_hi,diff_to_best,diff_to_best_ci95_lo,"
                 "diff_to_best_ci95_hi,indistinguishable_from_best,",
                 0),
      0u);
  EXPECT_EQ(split(csv.substr(csv.find('\n') + 1)).at(2), "2");  // the best point's rig.k
  const std::string table = ranked_table(plan, ranked, 1);
  EXPECT_NE(table.find("min |g.least_squares.scale_err_pct|"), std::string::npos) << table;
  EXPECT_NE(table.find("(1 more points in summary.csv)"), std::string::npos);
  EXPECT_EQ(best_point(plan, ranked),
            "best point 1: rig.k=2; g.least_squares.scale_err_pct 0.5 over 2 seeds (95 % "
            "interval 0.5 ... 0.5)\nthe best is NOT distinguishable from the other point: the "
            "95 % interval of the difference to it (Welch's, the seeds not common) holds 0\n");
  EXPECT_EQ(sensitivity_csv(plan, ranked), "");  // a grid has no indices
}

// The hand-made cases' intervals, worked out here: point 1 (the best) |err| 0.5, 0.5 and a
// failure; point 0 |err| 1, 2, 3.
TEST(Summary, IntervalsOfTheObjectiveAndOfTheDifferenceToTheBest) {
  const double t2 = 0.95 / std::sqrt(2.0 * 0.975 * 0.025);  // Student's t95, 2 dof
  const SweepPlan plan = plan_of();
  const auto ranked = summarize(plan, cases());
  const PointSummary &best = ranked[0], &p0 = ranked[1];
  EXPECT_EQ(best.objective_ci95.lo, 0.5);  // no scatter
  EXPECT_EQ(best.diff_to_best.mean, 0.0);
  EXPECT_FALSE(best.indistinguishable_from_best());
  EXPECT_NEAR(p0.objective_ci95.lo, 2.0 - t2 / std::sqrt(3.0), 1e-12);  // sd 1
  // Welch: va = 1 / 3, vb = 0, so nu = 2 and the half width t2 sqrt(1 / 3).
  EXPECT_DOUBLE_EQ(p0.diff_to_best.mean, 1.5);
  EXPECT_NEAR(p0.diff_to_best.dof, 2.0, 1e-12);
  EXPECT_NEAR(p0.diff_to_best.lo, 1.5 - t2 / std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(p0.indistinguishable_from_best());
  // Common seeds pair seeds 0 and 1 (point 1's seed 2 failed): differences 0.5 and 1.5.
  SweepSpec s = plan.spec();
  s.common_seeds = true;
  const auto paired = summarize(SweepPlan(s), cases());
  const double t1 = std::tan(M_PI * (0.975 - 0.5));  // Cauchy: Student's t, 1 dof
  EXPECT_DOUBLE_EQ(paired[1].diff_to_best.mean, 1.0);
  EXPECT_NEAR(paired[1].diff_to_best.hi, 1.0 + t1 * std::sqrt(0.5) / std::sqrt(2.0), 1e-9);
  // The csv: the best's difference 0 with no interval or mark, point 0's marked 1.
  std::stringstream csv(summary_csv(plan, ranked));
  std::string header, row_best, row_0;
  std::getline(csv, header);
  std::getline(csv, row_best);
  std::getline(csv, row_0);
  const auto h = split(header);
  const auto at = [&](const std::string& row, const std::string& name) {
    return split(row).at(static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin()));
  };
  EXPECT_EQ(at(row_best, "diff_to_best"), "0");
  EXPECT_EQ(at(row_best, "diff_to_best_ci95_lo"), "");
  EXPECT_EQ(at(row_best, "indistinguishable_from_best"), "");
  EXPECT_EQ(at(row_0, "diff_to_best"), "1.5");
  EXPECT_EQ(at(row_0, "indistinguishable_from_best"), "1");
}

// A sample's points with the objective y = 3 u0 + u1 of their unit coordinates (the
// parameters uniform on [0, 1], so a value is its u): sensitivity.csv's indices are y's.
std::vector<std::vector<std::string>> sensitivity_rows(SampleMethod method, std::size_t count) {
  SweepSpec s;
  s.channels = {"g"};
  s.objective.column = "g.least_squares.ci95_width_pct";
  s.sample.method = method;
  s.sample.count = count;
  Distribution u;
  u.kind = DistributionKind::kUniform;
  u.a = 0.0;
  u.b = 1.0;
  s.sample.params = {{"a", 1, u}, {"b", 2, u}};
  const SweepPlan plan(s);
  std::vector<PointSummary> ranked;
  for (std::size_t p = 0; p < plan.design().points.size(); ++p) {
    PointSummary ps;
    ps.point = p;
    const auto& x = plan.design().sample_rows[p];
    ps.objective = 3.0 * x[0] + x[1];
    ranked.push_back(ps);
  }
  std::stringstream csv(sensitivity_csv(plan, ranked));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(csv, line);) rows.push_back(split(line));
  return rows;
}

TEST(Sensitivity, MorrisCsvHasTheSlopes) {
  const auto rows = sensitivity_rows(SampleMethod::kMorris, 10);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"metric", "parameter", "mu", "mu_star", "sigma", "effects"}));
  // Effects: the slope times (levels - 1) / levels = 3/4 (samplers.hpp's level centres).
  EXPECT_EQ(rows[1][1], "a");
  EXPECT_NEAR(std::stod(rows[1][3]), 3.0 * 0.75, 1e-12);
  EXPECT_NEAR(std::stod(rows[2][3]), 1.0 * 0.75, 1e-12);
  EXPECT_EQ(rows[2][5], "10");
}

TEST(Sensitivity, SobolCsvHasTheVarianceShares) {
  // y = 3 u0 + u1, additive: S1 = ST = 9/10 and 1/10. Saltelli's S1 estimator scatters by
  // about 1/sqrt(N) times the output's spread over its variance: 0.05 at N = 1024 is over 3 of
  // its standard errors (the Ishigami test in sweep_sensitivity_test.cpp measures it).
  const auto rows = sensitivity_rows(SampleMethod::kSobol, 1024);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][2], "S1");
  for (std::size_t i : {1, 2}) {
    const double share = i == 1 ? 0.9 : 0.1;
    EXPECT_NEAR(std::stod(rows[i][2]), share, 0.05) << rows[i][2];
    EXPECT_NEAR(std::stod(rows[i][5]), share, 0.05) << rows[i][5];
    EXPECT_LE(std::stod(rows[i][3]), share);  // the intervals cover the shares
    EXPECT_GE(std::stod(rows[i][4]), share);
    EXPECT_LE(std::stod(rows[i][6]), share);
    EXPECT_GE(std::stod(rows[i][7]), share);
  }
}

TEST(Summary, ErrorColumnsRankByMagnitude) {
  EXPECT_TRUE(ranks_by_magnitude("g.least_squares.scale_err_pct"));
  EXPECT_TRUE(ranks_by_magnitude("g.zero_bias_err_mV"));
  EXPECT_FALSE(ranks_by_magnitude("g.least_squares.ci95_width_pct"));
  EXPECT_FALSE(ranks_by_magnitude("zeta"));
}

}  // namespace
}  // namespace gyrorig::sweep
