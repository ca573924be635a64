// The accelerometer's noise correlation at rest (tilt_inputs.hpp): for a first-order
// autoregressive noise x_k = rho x_(k-1) + e_k the integrated autocorrelation time is
// (1 + rho) / (1 - rho), the factor by which correlated samples inflate the variance of a mean.
#include "tilt_inputs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace gyrorig::pipeline {
namespace {

Eigen::VectorXd ar1(Eigen::Index n, double rho, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, 1e-3);
  Eigen::VectorXd x(n);
  x(0) = e(rng) / std::sqrt(1.0 - rho * rho);
  for (Eigen::Index i = 1; i < n; ++i) x(i) = rho * x(i - 1) + e(rng);
  return x;
}

TEST(RestCorrelationTimes, AnAutoregressiveNoiseGivesItsClosedFormOverTheRestOnly) {
  const Eigen::Index n = 40000;
  const double rho = 0.2;  // the presets' 50 Hz pole sampled at 200 Hz
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, (n - 1) / 200.0);
  Eigen::VectorXd a = ar1(n, rho, 7);
  // Outside the two rests the column swings: it must not count.
  for (Eigen::Index i = 0; i < n; ++i) {
    if (t(i) > 60.0 && t(i) < 140.0) a(i) += std::sin(t(i));
  }
  const std::map<std::string, Eigen::VectorXd> cols{{"a_V", a}, {"white_V", ar1(n, 0.0, 8)}};
  const std::vector<calib::TimeWindow> rest{{0.0, 60.0, "before"}, {140.0, 199.0, "after"}};
  const auto tau = rest_correlation_times({"a_V", "white_V", "absent_V"}, cols, t, rest);
  ASSERT_EQ(tau.size(), 3u);
  // 23 800 samples: the estimate's sd is about 0.05 at tau 1.5 (Geyer's sum over a few lags).
  EXPECT_NEAR(tau[0], (1.0 + rho) / (1.0 - rho), 0.15);
  EXPECT_NEAR(tau[1], 1.0, 0.1);
  EXPECT_EQ(tau[2], 1.0);  // not logged: taken as white
}

}  // namespace
}  // namespace gyrorig::pipeline
