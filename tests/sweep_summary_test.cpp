// The ranking's confidence (sweep/src/summary.cpp) on real sweeps whose truth is known: a key
// that touches nothing the calibration sees (the camera's field of view) is flat, and with
// common seeds its two points' difference is exactly 0 and the best is not distinguishable; the
// protractor's setting error (0.5 deg against none) is not flat, and the best stands out. The
// intervals are computed here again from results.csv's text.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "gyrorig/calib/distributions.hpp"
#include "gyrorig/sweep/results.hpp"
#include "sweep_fixtures.hpp"

namespace gyrorig::sweep {
namespace {

using testing::TempDir;
using testing::write_sweep;

std::string sweep_body(const std::string& seeds, const std::string& key) {
  return "seeds: " + seeds +
         "\ngrid:\n  trial.max_duration_s: [20]\n  calibrate.bootstrap_replicates: [50]\n  " + key +
         "\n";
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

// results.csv's objective column for each point, by seed (the magnitude: an error column).
std::vector<std::vector<double>> objective_by_point(const SweepPlan& plan, const SweepRun& run) {
  std::stringstream csv(results_csv(plan, run.cases));
  std::string line;
  std::getline(csv, line);
  const auto h = split(line);
  const auto col = static_cast<std::size_t>(
      std::find(h.begin(), h.end(), plan.spec().objective.column) - h.begin());
  std::vector<std::vector<double>> out(plan.design().points.size());
  while (std::getline(csv, line)) {
    const auto f = split(line);
    out.at(std::stoul(f.at(1))).push_back(std::abs(std::stod(f.at(col))));
  }
  return out;
}

struct Sweep {
  TempDir dir{"sweep_summary"};
  SweepPlan plan;
  SweepRun run;
  std::vector<PointSummary> ranked;
  explicit Sweep(const std::string& body) : plan(read_sweep_file(write_sweep(dir, body))) {
    RunOptions o;
    o.threads = 2;
    run = run_sweep(plan, o);
    for (const auto& c : run.cases) EXPECT_EQ(c.status, core::TrialStatus::kOk) << c.reason;
    ranked = summarize(plan, run.cases);
  }
};

TEST(SummaryOnSweeps, AFlatKeyOnCommonSeedsDiffersByExactlyZero) {
  const Sweep s(sweep_body("{count: 3, common: true}", "camera.fov_y_deg: [30, 40]"));
  ASSERT_EQ(s.ranked.size(), 2u);
  const auto& other = s.ranked[1];
  EXPECT_EQ(other.diff_to_best.n, 3u);
  EXPECT_EQ(other.diff_to_best.mean, 0.0);
  EXPECT_EQ(other.diff_to_best.lo, 0.0);
  EXPECT_EQ(other.diff_to_best.hi, 0.0);
  EXPECT_TRUE(other.indistinguishable_from_best());
  EXPECT_EQ(s.ranked[0].objective, other.objective);
  const std::string best = best_point(s.plan, s.ranked);
  EXPECT_NE(best.find("the best is NOT distinguishable from the other point"), std::string::npos)
      << best;
  const std::string csv = summary_csv(s.plan, s.ranked);
  EXPECT_NE(csv.find(",0,0,0,1,"), std::string::npos) << csv;  // diff, its interval, the mark
}

TEST(SummaryOnSweeps, AFlatKeyOnSeedsOfTheirOwnIsJudgedByWelch) {
  // Without common seeds the two points draw other noise: a difference that is not 0, whose
  // Welch interval (computed here from results.csv) still holds 0.
  const Sweep s(sweep_body("3", "camera.fov_y_deg: [30, 40]"));
  const auto y = objective_by_point(s.plan, s.run);
  const auto& best = y.at(s.ranked[0].point);
  const auto& other = y.at(s.ranked[1].point);
  const auto moments = [](const std::vector<double>& v) {
    const double k = static_cast<double>(v.size());
    double m = 0.0, ss = 0.0;
    for (double x : v) m += x / k;
    for (double x : v) ss += (x - m) * (x - m);
    return std::pair<double, double>{m, ss / (k - 1.0) / k};
  };
  const auto [mo, vo] = moments(other);
  const auto [mb, vb] = moments(best);
  const double nu = (vo + vb) * (vo + vb) / (vo * vo / 2.0 + vb * vb / 2.0);
  const double half = calib::student_t_quantile(0.975, nu) * std::sqrt(vo + vb);
  const auto& d = s.ranked[1].diff_to_best;
  EXPECT_NE(d.mean, 0.0);
  EXPECT_NEAR(d.mean, mo - mb, 1e-12);
  EXPECT_NEAR(d.lo, mo - mb - half, 1e-9);
  EXPECT_NEAR(d.hi, mo - mb + half, 1e-9);
  EXPECT_TRUE(s.ranked[1].indistinguishable_from_best());
  EXPECT_NE(best_point(s.plan, s.ranked).find("Welch's"), std::string::npos);
}

TEST(SummaryOnSweeps, AProtractorErrorOnCommonSeedsIsToldApart) {
  const std::size_t n = 6;
  const Sweep s(sweep_body("{count: " + std::to_string(n) + ", common: true}",
                           "sensors.pot_static.angle_setting_std_deg: [0.5, 0]\n"
                           "  calibrate.zero_rate_scale: [true]"));
  ASSERT_EQ(s.ranked[0].point, 1u);  // the exact protractor
  const auto y = objective_by_point(s.plan, s.run);
  ASSERT_EQ(y[0].size(), n);
  // The paired t interval, here: the differences seed by seed, their mean and sd.
  std::vector<double> d;
  for (std::size_t j = 0; j < n; ++j) d.push_back(y[0][j] - y[1][j]);
  const double k = static_cast<double>(n);
  double m = 0.0, ss = 0.0;
  for (double x : d) m += x / k;
  for (double x : d) ss += (x - m) * (x - m);
  const double half =
      calib::student_t_quantile(0.975, k - 1.0) * std::sqrt(ss / (k - 1.0)) / std::sqrt(k);
  const auto& diff = s.ranked[1].diff_to_best;
  EXPECT_NEAR(diff.mean, m, 1e-12);
  EXPECT_NEAR(diff.lo, m - half, 1e-12);
  EXPECT_NEAR(diff.hi, m + half, 1e-12);
  EXPECT_GT(diff.lo, 0.0) << "the 0.5 deg protractor is not told from the exact one";
  EXPECT_FALSE(s.ranked[1].indistinguishable_from_best());
  const std::string best = best_point(s.plan, s.ranked);
  EXPECT_NE(best.find("the best is distinguishable from the other point"), std::string::npos)
      << best;
  EXPECT_NE(best.find("paired over common seeds"), std::string::npos) << best;
}

}  // namespace
}  // namespace gyrorig::sweep
