#include "gyro_zero_bias.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/calib/stats.hpp"

namespace gyrorig::calib {
namespace {

using Eigen::Index;

TEST(GyroZeroBias, TheRestMeanWithItsNormalInterval) {
  Eigen::VectorXd V(40);
  for (Index i = 0; i < 40; ++i) V(i) = 1.5 + (i % 2 ? 1e-3 : -1e-3);
  RestSamples rest;
  rest.windows = {{}, {}};
  for (Index i = 0; i < 20; ++i) rest.windows[0].push_back(i);
  for (Index i = 20; i < 40; ++i) rest.windows[1].push_back(i);
  const ZeroBiasStep s = zero_bias_at_rest(V, rest, 0.0);
  EXPECT_NEAR(s.zero_bias.value_V, 1.5, 1e-15);
  EXPECT_EQ(s.zero_bias_V.value, s.zero_bias.value_V);
  EXPECT_EQ(s.zero_bias_V.std_error, s.zero_bias.std_error_V);
  EXPECT_NEAR(s.zero_bias_V.ci95_hi - s.zero_bias_V.value, kZ95 * s.zero_bias.std_error_V, 1e-15);
  EXPECT_EQ(s.zero_bias_V.uncertainty, "effective sample size");
}

// V = Kc omega + ZB + b over the swing, with the first 5 s window's bias b1 and the second's
// b2: the RMS of (b1, b2) exactly, whatever the rate does.
TEST(GyroZeroBias, SwingBiasShiftIsTheRmsOfTheWindowsBias) {
  const double fs = 10.0, kc = 0.002, zb = 1.5;
  const Index n = 125;  // two whole 50-sample windows; the last 25 samples make no window
  Eigen::VectorXd omega(n), V(n);
  for (Index i = 0; i < n; ++i) {
    omega(i) = 150.0 * std::sin(0.3 * double(i));
    V(i) = kc * omega(i) + zb + (i < 50 ? 3e-3 : i < 100 ? -1e-3 : 0.2);
  }
  const Line ls{kc, 1.234};
  EXPECT_NEAR(swing_bias_shift(V, omega, ls, zb, fs), std::sqrt((9e-6 + 1e-6) / 2.0), 1e-12);
  // Shorter than one window: the intercept's distance from ZB.
  EXPECT_NEAR(swing_bias_shift(V.head(49), omega.head(49), ls, zb, fs), 1.5 - 1.234, 1e-12);
}

}  // namespace
}  // namespace gyrorig::calib
