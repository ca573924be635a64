// The noise processes against their closed forms: white-noise variance N^2 fs, Gauss-Markov
// steady variance and correlation, rate random walk variance K^2 t, the flicker bank's Allan
// floor 0.664 B, and the coarse grid's interpolation.
#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/sensors/noise.hpp"

namespace gyrorig::sensors {
namespace {

constexpr double kFloor = 0.6642824702;  // sqrt(2 ln 2 / pi): flicker Allan floor per unit B

TEST(Noise, WhiteNoiseSigmaIsDensityTimesRootRate) {
  core::RandomStream s(11);
  const double density = 0.02, rate = 2000.0;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(400000, 3.0);
  add_white_noise(x, density, rate, s);
  const double var = (x.array() - x.mean()).square().mean();
  // Relative standard error of a variance from n samples: sqrt(2 / n) = 0.22 %; 5 sigma.
  EXPECT_NEAR(var / (density * density * rate), 1.0, 5 * std::sqrt(2.0 / 400000));
}

TEST(Noise, ZeroDensityDrawsNothing) {
  core::RandomStream a(3), b(3);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(10);
  add_white_noise(x, 0.0, 100.0, a);
  EXPECT_EQ(x, Eigen::VectorXd::Ones(10));
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Noise, GaussMarkovKeepsItsVarianceAndCorrelation) {
  const FlickerBank one{{1.0}, {2.0}};  // tau 1 s, sigma 2
  core::RandomStream bias(5), walk(6);
  const double rate = 100.0;
  const Eigen::VectorXd x = slow_bias(one, 0.0, rate, 1000000, 1, bias, walk);
  const double var = (x.array() - x.mean()).square().mean();
  // 10^4 s hold about 5000 independent stretches of 2 tau: variance to sqrt(2 / 5000) = 2 %,
  // so 10 % is 5 sigma; the lag-tau correlation exp(-1) to about 0.02, so 0.06 is 3 sigma.
  EXPECT_NEAR(var / 4.0, 1.0, 0.10);
  const Eigen::Index lag = 100;  // 1 s
  const Eigen::VectorXd a = x.head(x.size() - lag).array() - x.mean();
  const Eigen::VectorXd b = x.tail(x.size() - lag).array() - x.mean();
  EXPECT_NEAR(a.dot(b) / static_cast<double>(a.size()) / var, std::exp(-1.0), 0.06);
}

TEST(Noise, RateRandomWalkVarianceGrowsAsKSquaredT) {
  const double k = 0.05, rate = 100.0;
  const int runs = 2000;
  double sum2 = 0.0;
  for (int r = 0; r < runs; ++r) {
    core::RandomStream bias(1), walk(core::stream_seed(9, "walk", std::to_string(r)));
    const Eigen::VectorXd b = slow_bias(FlickerBank{}, k, rate, 1001, 1, bias, walk);
    EXPECT_EQ(b[0], 0.0);
    sum2 += b[1000] * b[1000];  // at t = 10 s
  }
  // Variance of a variance from 2000 runs: sqrt(2 / 2000) = 3.2 %; 5 sigma.
  EXPECT_NEAR(sum2 / runs / (k * k * 10.0), 1.0, 5 * std::sqrt(2.0 / runs));
}

TEST(Noise, FlickerBankFloorIsTheBiasInstability) {
  const FlickerBank bank = flicker_bank(0.03, 0.1, 1000.0);
  EXPECT_EQ(bank.tau_s.size(), 9u);  // two per decade over four decades
  EXPECT_NEAR(bank.tau_s.front(), 0.1, 1e-15);
  EXPECT_NEAR(bank.tau_s.back(), 1000.0, 1e-9);
  // A finite band only approaches the 1/f floor: within 3 % from 20 tau_min to tau_max / 5
  // (the design margin of the default band, docs/sensors.md).
  for (double tau : {2.0, 5.0, 10.0, 30.0, 100.0, 200.0}) {
    EXPECT_NEAR(std::sqrt(flicker_bank_allan_variance(bank, tau)) / (kFloor * 0.03), 1.0, 0.03)
        << tau;
  }
  EXPECT_TRUE(flicker_bank(0.0, 0.1, 1000.0).tau_s.empty());
}

TEST(Noise, SlowTermsAreLinearBetweenCoarseSamples) {
  EXPECT_EQ(slow_noise_decimation(2000.0, 0.1), 20);   // 10 ms: tau_min / 10
  EXPECT_EQ(slow_noise_decimation(2000.0, 0.05), 10);  // 5 ms
  EXPECT_EQ(slow_noise_decimation(2000.0, 10.0), 20);  // capped at 10 ms
  EXPECT_EQ(slow_noise_decimation(50.0, 0.1), 1);
  core::RandomStream b1(1), w1(2);
  const Eigen::VectorXd x = slow_bias(flicker_bank(1.0, 0.1, 10.0), 0.1, 2000.0, 95, 10, b1, w1);
  for (int k = 0; k + 10 < 95; k += 10) {
    for (int i = 1; i < 10; ++i) {
      EXPECT_NEAR(x[k + i], x[k] + (x[k + 10] - x[k]) * i / 10.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace gyrorig::sensors
