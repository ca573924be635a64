// The intervals of a ranking (sweep/src/ranking.cpp) against sums worked out by hand and
// Student's t in closed form (2 degrees of freedom: t = (2p - 1) / sqrt(2 p (1 - p))).
#include "gyrorig/sweep/ranking.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/calib/distributions.hpp"

namespace gyrorig::sweep {
namespace {

const double kT95Dof2 = 0.95 / std::sqrt(2.0 * 0.975 * 0.025);

TEST(Ranking, MeanIntervalIsStudentsOverTheFiniteValues) {
  // 1, 2, 6 (and a missing seed): mean 3, sd sqrt(7), 2 dof.
  const Interval95 i = mean_interval95({1.0, kNoValue, 2.0, 6.0});
  EXPECT_EQ(i.n, 3u);
  EXPECT_DOUBLE_EQ(i.mean, 3.0);
  EXPECT_DOUBLE_EQ(i.dof, 2.0);
  const double half = kT95Dof2 * std::sqrt(7.0) / std::sqrt(3.0);
  EXPECT_NEAR(i.lo, 3.0 - half, 1e-12);
  EXPECT_NEAR(i.hi, 3.0 + half, 1e-12);
  EXPECT_TRUE(i.holds_zero());  // 3 - 10.7
  // One value: a mean without an interval, which holds nothing.
  const Interval95 one = mean_interval95({4.0});
  EXPECT_EQ(one.mean, 4.0);
  EXPECT_TRUE(std::isnan(one.lo));
  EXPECT_FALSE(one.holds_zero());
  EXPECT_TRUE(std::isnan(mean_interval95({}).mean));
}

TEST(Ranking, PairedDifferenceUsesTheSeedsBothHave) {
  // Seed 1 is missing on b: the pairs are seeds 0, 2, 3, differences 1, 1.5, 2 (sd 0.5).
  const Interval95 d = paired_difference95({2.0, 9.0, 5.0, 7.0}, {1.0, kNoValue, 3.5, 5.0});
  EXPECT_EQ(d.n, 3u);
  EXPECT_DOUBLE_EQ(d.mean, 1.5);
  EXPECT_NEAR(d.lo, 1.5 - kT95Dof2 * 0.5 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(d.hi, 1.5 + kT95Dof2 * 0.5 / std::sqrt(3.0), 1e-12);
  EXPECT_FALSE(d.holds_zero());  // 1.5 - 1.24
  // Equal values seed by seed: exactly 0, an interval of width 0 that holds it.
  const Interval95 z = paired_difference95({0.3, 0.1, 0.7}, {0.3, 0.1, 0.7});
  EXPECT_EQ(z.mean, 0.0);
  EXPECT_EQ(z.lo, 0.0);
  EXPECT_EQ(z.hi, 0.0);
  EXPECT_TRUE(z.holds_zero());
}

TEST(Ranking, WelchsIntervalForSeedsThatAreNotPaired) {
  // a: 1, 2, 6 (mean 3, var 7); b: 2, 4 (mean 3, var 2): va = 7 / 3, vb = 2 / 2.
  const Interval95 w = welch_difference95({1.0, 2.0, 6.0}, {2.0, 4.0});
  const double va = 7.0 / 3.0, vb = 1.0;
  const double nu = (va + vb) * (va + vb) / (va * va / 2.0 + vb * vb / 1.0);
  EXPECT_DOUBLE_EQ(w.mean, 0.0);
  EXPECT_NEAR(w.dof, nu, 1e-12);
  const double half = calib::student_t_quantile(0.975, nu) * std::sqrt(va + vb);
  EXPECT_NEAR(w.lo, -half, 1e-12);
  EXPECT_NEAR(w.hi, half, 1e-12);
  // Welch's dof lies between the smaller sample's n - 1 and the pooled na + nb - 2.
  EXPECT_GT(w.dof, 1.0);
  EXPECT_LT(w.dof, 3.0);
  // No scatter on either side: the difference is exact.
  const Interval95 exact = welch_difference95({2.0, 2.0}, {0.5, 0.5, 0.5});
  EXPECT_EQ(exact.lo, 1.5);
  EXPECT_EQ(exact.hi, 1.5);
  EXPECT_FALSE(exact.holds_zero());
  // A side with one value: a difference, no interval.
  EXPECT_TRUE(std::isnan(welch_difference95({1.0}, {2.0, 3.0}).lo));
}

TEST(Ranking, SampleMomentsSkipMissingValues) {
  EXPECT_DOUBLE_EQ(sample_mean({1.0, kNoValue, 3.0}), 2.0);
  EXPECT_DOUBLE_EQ(sample_sd({1.0, kNoValue, 3.0}), std::sqrt(2.0));
  EXPECT_TRUE(std::isnan(sample_sd({1.0})));
}

}  // namespace
}  // namespace gyrorig::sweep
