#include "rounded_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/core/random.hpp"
#include "measurement_noise.hpp"

namespace gyrorig::calib {
namespace {

using Eigen::Index;
using Eigen::VectorXd;

constexpr double kLsb = 3.3 / 4096.0;  // the 12-bit logger's step, V

// n samples of N(place, sigma^2) (in codes) rounded to codes of kLsb, from an offset off zero.
VectorXd rounded(core::RandomStream& rng, Index n, double place, double sigma) {
  VectorXd v(n);
  for (Index i = 0; i < n; ++i) v(i) = (1500.0 + std::round(place + sigma * rng.normal())) * kLsb;
  return v;
}

std::vector<std::vector<Index>> one_window(Index n) {
  std::vector<Index> w(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) w[static_cast<std::size_t>(i)] = i;
  return {w};
}

double phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// The variance of round(X), X ~ N(place, sigma^2), in codes^2: summed over the codes.
double rounded_variance(double place, double sigma) {
  double m = 0.0, m2 = 0.0;
  for (int k = -20; k <= 20; ++k) {
    const double p = phi((k + 0.5 - place) / sigma) - phi((k - 0.5 - place) / sigma);
    m += p * k;
    m2 += p * k * k;
  }
  return m2 - m * m;
}

// At 0.44 LSB (the paper gyro's rest noise on the 12-bit logger) the scatter at rest depends
// on where the rest sits in its code, 0.93 to 1.07 of sigma^2 + lsb^2 / 12; the fit gives the
// swing's sigma^2 + lsb^2 / 12 at every place. 300 rests of 1000 samples per place: the mean
// of the fits within 3 standard errors of the truth, where the scatter's mean is off by many.
TEST(RoundedNoise, TheSwingsNoiseWhereverTheRestSitsInItsCode) {
  const double sigma = 0.44, truth = sigma * sigma + 1.0 / 12.0;
  const Index n = 1000;
  const int rests = 300;
  for (double place : {0.0, 0.25, 0.5}) {
    core::RandomStream rng(7, "rounded_noise", std::to_string(place));
    double sum = 0.0, sum2 = 0.0, scatter = 0.0;
    for (int r = 0; r < rests; ++r) {
      const VectorXd v = rounded(rng, n, place, sigma);
      const RoundedNoise f = rounded_noise(v, one_window(n), kLsb);
      ASSERT_TRUE(f.fitted);
      EXPECT_DOUBLE_EQ(f.swing_variance, f.analog_variance + kLsb * kLsb / 12.0);
      const double x = f.swing_variance / (kLsb * kLsb);
      sum += x;
      sum2 += x * x;
      scatter += pooled_variance(v, one_window(n)) / (kLsb * kLsb) / rests;
    }
    const double mean = sum / rests, se = std::sqrt((sum2 / rests - mean * mean) / rests);
    EXPECT_NEAR(mean, truth, 3.0 * se) << "place " << place;
    // The scatter at rest is the closed form's, which the place moves by 7 %.
    const double at_rest = rounded_variance(place, sigma);
    EXPECT_NEAR(scatter, at_rest, 0.01 * at_rest) << "place " << place;
    if (place != 0.25) {  // at a quarter code the place's first term vanishes
      EXPECT_GT(std::abs(at_rest / truth - 1.0), 0.05) << "place " << place;
      EXPECT_GT(std::abs(scatter - truth), 10.0 * se) << "place " << place;
    }
  }
}

// Two rests at different places share one sigma: fitted together, each at its own place.
TEST(RoundedNoise, RestsAtTwoPlacesShareOneSigma) {
  const double sigma = 0.35;
  core::RandomStream rng(3, "rounded_noise", "two");
  VectorXd v(4000);
  v.head(2000) = rounded(rng, 2000, 0.0, sigma);
  v.tail(2000) = rounded(rng, 2000, 7.5, sigma);
  std::vector<Index> a, b;
  for (Index i = 0; i < 2000; ++i) {
    a.push_back(i);
    b.push_back(2000 + i);
  }
  const RoundedNoise f = rounded_noise(v, {a, b}, kLsb);
  ASSERT_TRUE(f.fitted);
  // sigma^2 / 4000 * 2 is its variance for white noise; the rounding adds little to that.
  EXPECT_NEAR(f.analog_variance / (kLsb * kLsb), sigma * sigma,
              4.0 * sigma * sigma * std::sqrt(2.0 / 4000));
}

// A rest on one code has no analog noise to show: the swing gets the rounding's lsb^2 / 12
// and an analog part below (1/30 LSB)^2, the floor where the fit stops.
TEST(RoundedNoise, ARestOnOneCodeLeavesTheRounding) {
  const VectorXd v = VectorXd::Constant(500, 1234.0 * kLsb);
  const RoundedNoise f = rounded_noise(v, one_window(500), kLsb);
  EXPECT_TRUE(f.fitted);
  EXPECT_LE(f.analog_variance, kLsb * kLsb / 900.0 * (1 + 1e-6));
  EXPECT_NEAR(f.swing_variance, kLsb * kLsb / 12.0, kLsb * kLsb / 800.0);
}

// What it does not fit, it gives as the rest's scatter, never below lsb^2 / 12.
TEST(RoundedNoise, UnfittedItIsTheScatterAtRestNeverBelowTheStep) {
  core::RandomStream rng(5, "rounded_noise", "unfitted");
  const Index n = 800;
  const auto w = one_window(n);
  // A code or more of scatter: the place no longer matters.
  const VectorXd wide = rounded(rng, n, 0.3, 3.0);
  RoundedNoise f = rounded_noise(wide, w, kLsb);
  EXPECT_FALSE(f.fitted);
  EXPECT_EQ(f.swing_variance, pooled_variance(wide, w));
  EXPECT_EQ(f.analog_variance, f.swing_variance - kLsb * kLsb / 12.0);
  // Samples off the grid (averaged, or another ADC's step).
  VectorXd off = rounded(rng, n, 0.3, 0.4);
  off(17) += 0.3 * kLsb;
  f = rounded_noise(off, w, kLsb);
  EXPECT_FALSE(f.fitted);
  EXPECT_EQ(f.swing_variance, pooled_variance(off, w));
  // No step stated.
  f = rounded_noise(off, w, 0.0);
  EXPECT_FALSE(f.fitted);
  EXPECT_EQ(f.swing_variance, pooled_variance(off, w));
  EXPECT_EQ(f.analog_variance, f.swing_variance);
  // A spike 60 codes out in a long rest, which still scatters under a code: its scatter, as
  // it is (no normal under a code spans that).
  const Index long_n = 8000;
  VectorXd spike = rounded(rng, long_n, 0.3, 0.4);
  spike(5) += 60.0 * kLsb;
  const auto long_w = one_window(long_n);
  ASSERT_LT(pooled_variance(spike, long_w), kLsb * kLsb);
  f = rounded_noise(spike, long_w, kLsb);
  EXPECT_FALSE(f.fitted);
  EXPECT_EQ(f.swing_variance, pooled_variance(spike, long_w));
  // No window of two samples; and a quiet one floored at the step.
  f = rounded_noise(off, {{3}}, kLsb);
  EXPECT_FALSE(f.fitted);
  EXPECT_EQ(f.swing_variance, kLsb * kLsb / 12.0);
  EXPECT_EQ(f.analog_variance, 0.0);
}

}  // namespace
}  // namespace gyrorig::calib
