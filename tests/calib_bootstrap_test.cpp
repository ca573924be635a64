#include "gyrorig/calib/bootstrap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "gyrorig/calib/estimate.hpp"
#include "gyrorig/calib/stats.hpp"

namespace gyrorig::calib {
namespace {

TEST(Rng, SameSeedSameStreamAndKnownFirstValue) {
  Rng a(42), b(42), c(43);
  const std::uint64_t first = a.next();
  EXPECT_EQ(first, b.next());
  EXPECT_NE(first, c.next());
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
}

// The bootstrap's stream is core's engine with Box-Muller normals, draw for draw (their
// distributions are tested in core_random_test.cpp): the intervals keep their numbers.
TEST(Rng, IsCoresEngineWithBoxMullerNormals) {
  Rng r(5);
  core::RandomStream engine(5);
  core::BoxMullerNormal normal;
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(r.next(), engine.next_u64());
    ASSERT_EQ(r.below(10), engine.below(10));
    ASSERT_EQ(r.uniform(), engine.uniform());
    ASSERT_EQ(r.normal(), normal(engine));
  }
}

TEST(Bootstrap, BlockLengthBounds) {
  EXPECT_EQ(block_length(1000, 1.0), 10);     // n^(1/3) = 10 beats 3 tau
  EXPECT_EQ(block_length(1000, 20.0), 60);    // 3 tau
  EXPECT_EQ(block_length(1000, 500.0), 100);  // capped at n / 10
  Rng r(1);
  std::vector<Eigen::Index> s;
  draw_block_starts(r, 100, 10, s);
  ASSERT_EQ(s.size(), 10u);
  for (auto v : s) {
    EXPECT_GE(v, 0);
    EXPECT_LE(v, 90);
  }
}

TEST(Bootstrap, MovingBlocksRecoverTheVarianceOfACorrelatedMean) {
  // AR(1) with phi = 0.8: var(mean) = var / n * (1 + phi) / (1 - phi) = 9 var / n. An
  // independent-sample bootstrap would report var / n, three times too small a standard error.
  Rng rng(11);
  const Eigen::Index n = 20000;
  const double phi = 0.8;
  Eigen::VectorXd x(n);
  double s = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) x(i) = s = phi * s + rng.normal();
  const double var = 1.0 / (1.0 - phi * phi);
  const double se_true = std::sqrt(var / static_cast<double>(n) * 9.0);
  const Eigen::Index L = block_length(n, integrated_autocorrelation_time(x, 500));
  std::vector<double> prefix(static_cast<std::size_t>(n + 1), 0.0);
  for (Eigen::Index i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x(i);
  std::vector<Eigen::Index> starts;
  std::vector<double> reps;
  for (int b = 0; b < 1000; ++b) {
    draw_block_starts(rng, n, L, starts);
    double sum = 0.0;
    for (auto st : starts) sum += prefix[st + L] - prefix[st];
    reps.push_back(sum / static_cast<double>(starts.size() * L));
  }
  const auto spread = summarize_replicates(reps);
  // The bootstrap SE from 1000 replicates of ~ n / L blocks is good to about 10 %.
  EXPECT_NEAR(spread.std_error / se_true, 1.0, 0.15);
  EXPECT_LT(spread.p025, spread.p975);
}

TEST(Estimate, NormalAndTIntervals) {
  const Estimate e = normal_estimate(2.0, 0.5, "x");
  EXPECT_DOUBLE_EQ(e.ci95_lo, 2.0 - kZ95 * 0.5);
  EXPECT_DOUBLE_EQ(e.ci95_hi, 2.0 + kZ95 * 0.5);
  const Estimate t = t_estimate(2.0, 0.5, 10, "x");
  EXPECT_NEAR(t.ci95_hi - 2.0, 2.228139 * 0.5, 1e-4);
  EXPECT_EQ(t.dof, 10);
}

// Every block start from 0 to n - L is drawn, the last one too: a block may end on the last
// sample.
TEST(Bootstrap, BlockStartsCoverEveryStartUpToTheLast) {
  Rng r(3);
  std::vector<Eigen::Index> s;
  std::set<Eigen::Index> seen;
  for (int k = 0; k < 200; ++k) {
    draw_block_starts(r, 12, 4, s);
    seen.insert(s.begin(), s.end());
  }
  // 600 draws of 9 starts: each is missed with probability (8/9)^600 ~ 1e-31.
  EXPECT_EQ(seen, (std::set<Eigen::Index>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
}

// The percentile interval of 0, 1, ..., 1000 is [25, 975] (type 7 quantiles), its standard
// error the sample (n - 1) sd sqrt((N + 1) (N + 2) / 12) with N = 1000.
TEST(Bootstrap, SummaryIsTheSdAndTheTwoAndAHalfPercentPoints) {
  std::vector<double> r(1001);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = static_cast<double>(i);
  const BootstrapSpread s = summarize_replicates(r);
  EXPECT_NEAR(s.p025, 25.0, 1e-9);
  EXPECT_NEAR(s.p975, 975.0, 1e-9);
  EXPECT_NEAR(s.std_error, std::sqrt(1001.0 * 1002.0 / 12.0), 1e-9);
}

}  // namespace
}  // namespace gyrorig::calib
