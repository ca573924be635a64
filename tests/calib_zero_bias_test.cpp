#include "gyrorig/calib/zero_bias.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/calib/stats.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {
namespace {

std::vector<Eigen::Index> range(Eigen::Index a, Eigen::Index b) {
  std::vector<Eigen::Index> v;
  for (Eigen::Index i = a; i < b; ++i) v.push_back(i);
  return v;
}

TEST(ZeroBias, WindowsSelectSamplesByTime) {
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);  // 0, 0.1, ..., 1
  const auto idx = samples_in_windows(t, {{0.0, 0.25, ""}, {0.75, 1.0, ""}});
  EXPECT_EQ(idx, (std::vector<Eigen::Index>{0, 1, 2, 8, 9, 10}));
}

TEST(ZeroBias, MeanOverBothRestPeriods) {
  Eigen::VectorXd V = Eigen::VectorXd::Constant(100, 9.0);  // the swing, never used
  V.head(20).setConstant(1.5);
  V.tail(30).setConstant(1.6);
  V(3) = 1.7;
  const ZeroBias zb = estimate_zero_bias(V, {range(0, 20), range(70, 100)}, 0.0);
  EXPECT_NEAR(zb.value_V, (19 * 1.5 + 1.7 + 30 * 1.6) / 50.0, 1e-14);
  EXPECT_EQ(zb.n_samples, 50);
}

TEST(ZeroBias, StandardErrorMatchesTheSpreadOfCorrelatedMeans) {
  // AR(1) noise (phi = 0.7, tau = 5.67) at rest: the reported SE must match the actual spread
  // of the mean over many rest periods; sigma / sqrt(n) would be 2.4 times too small.
  const double phi = 0.7, sigma_e = 1e-3;
  const Eigen::Index n = 1000;
  Rng rng(9);
  double s1 = 0, s2 = 0, se_sum = 0;
  const int trials = 400;
  for (int k = 0; k < trials; ++k) {
    Eigen::VectorXd V(n);
    double s = sigma_e * rng.normal() / std::sqrt(1 - phi * phi);
    for (Eigen::Index i = 0; i < n; ++i) V(i) = 1.5 + (s = phi * s + sigma_e * rng.normal());
    const ZeroBias zb = estimate_zero_bias(V, {range(0, n)}, 0.0);
    s1 += zb.value_V - 1.5;
    s2 += (zb.value_V - 1.5) * (zb.value_V - 1.5);
    se_sum += zb.std_error_V;
  }
  const double spread = std::sqrt(s2 / trials - (s1 / trials) * (s1 / trials));
  // The spread itself is known to sqrt(1 / (2 * 400)) = 3.5 %; the SE estimate is biased low by
  // a few % for n / tau = 176 effective samples. 12 % covers both at 3 sigma.
  EXPECT_NEAR(se_sum / trials / spread, 1.0, 0.12);
}

TEST(ZeroBias, QuantizedFlatRestKeepsAnHonestFloor) {
  // Noise far below the ADC step: every sample equal. The mean is then only known to within
  // the step, so the SE is lsb / pi / sqrt(3), not zero.
  const double lsb = 3.3 / 4096.0;
  const Eigen::VectorXd V = Eigen::VectorXd::Constant(500, 1860 * lsb);
  const ZeroBias zb = estimate_zero_bias(V, {range(0, 500)}, lsb);
  EXPECT_NEAR(zb.std_error_V, lsb / core::kPi / std::sqrt(3.0), 1e-12);
  const ZeroBias unknown = estimate_zero_bias(V, {range(0, 500)}, 0.0);
  EXPECT_EQ(unknown.std_error_V, 0.0);
}

TEST(ZeroBias, RejectsTooFewSamples) {
  const Eigen::VectorXd V = Eigen::VectorXd::Constant(50, 1.5);
  EXPECT_THROW(estimate_zero_bias(V, {range(0, 5)}, 0.0), core::InputError);
}

// Two rest periods of unequal length and noise: the pooled mean's variance weighs each
// window's s_i^2 tau_i / n_i by its share (n_i / N) squared.
TEST(ZeroBias, StandardErrorPoolsTheWindowsByTheirSharesSquared) {
  Eigen::VectorXd V(100);
  for (Eigen::Index i = 0; i < 100; ++i) V(i) = 1.5 + (i % 2 ? 1e-3 : -1e-3) * (i < 20 ? 1 : 4);
  const auto a = range(0, 20), b = range(20, 100);
  const ZeroBias zb = estimate_zero_bias(V, {a, b}, 0.0);
  const auto part = [&](Eigen::Index from, Eigen::Index n) {
    const Eigen::VectorXd v = V.segment(from, n);
    const double share = static_cast<double>(n) / 100.0;
    return share * share * variance_of(v) * integrated_autocorrelation_time(v, n / 4) /
           static_cast<double>(n);
  };
  EXPECT_NEAR(zb.std_error_V, std::sqrt(part(0, 20) + part(20, 80)), 1e-15);
}

}  // namespace
}  // namespace gyrorig::calib
