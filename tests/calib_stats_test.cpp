#include "gyrorig/calib/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/calib/bootstrap.hpp"

namespace gyrorig::calib {
namespace {

TEST(Stats, MomentsAgainstHandSums) {
  Eigen::VectorXd x(5);
  x << 2.0, 4.0, 4.0, 5.0, 10.0;  // mean 5, squared deviations 9+1+1+0+25 = 36
  EXPECT_DOUBLE_EQ(mean_of(x), 5.0);
  EXPECT_DOUBLE_EQ(variance_of(x), 36.0 / 4.0);
  EXPECT_EQ(variance_of(x.head(1)), 0.0);
}

TEST(Stats, QuantileIsNumpysLinearInterpolation) {
  // numpy.quantile([1, 3, 4, 8, 9, 20], [0, .25, .5, .9, 1]) = 1, 3.25, 6, 14.5, 20.
  const std::vector<double> v{9, 1, 20, 4, 8, 3};
  EXPECT_DOUBLE_EQ(quantile_of(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_of(v, 0.25), 3.25);
  EXPECT_DOUBLE_EQ(quantile_of(v, 0.5), 6.0);
  EXPECT_DOUBLE_EQ(quantile_of(v, 0.9), 14.5);
  EXPECT_DOUBLE_EQ(quantile_of(v, 1.0), 20.0);
}

TEST(Stats, AutocorrelationTimeOfWhiteAndAr1Noise) {
  // AR(1) x_t = phi x_t-1 + e_t has rho_k = phi^k and tau = (1 + phi) / (1 - phi).
  Rng rng(7);
  const Eigen::Index n = 200000;
  for (double phi : {0.0, 0.5, 0.9}) {
    Eigen::VectorXd x(n);
    double s = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) x(i) = s = phi * s + rng.normal();
    const double expected = (1.0 + phi) / (1.0 - phi);
    // Sampling error of tau over n samples is about tau * sqrt(2 * window / n) (a few %).
    EXPECT_NEAR(integrated_autocorrelation_time(x, 2000), expected, 0.06 * expected) << phi;
  }
}

TEST(Stats, AutocorrelationTimeNeverBelowOne) {
  // Alternating signs: rho_1 = -1, so the pairs sum to zero; treated as white.
  Eigen::VectorXd x(100);
  for (Eigen::Index i = 0; i < 100; ++i) x(i) = (i % 2 == 0) ? 1.0 : -1.0;
  EXPECT_DOUBLE_EQ(integrated_autocorrelation_time(x, 20), 1.0);
}

TEST(Stats, StudentT95AgainstTables) {
  // Exact 0.975 quantiles (R: qt(0.975, df)); the tolerances are the expansion's truncation
  // error, which shrinks as dof^-5.
  EXPECT_NEAR(student_t95(3), 3.182446, 0.004);
  EXPECT_NEAR(student_t95(5), 2.570582, 3e-4);
  EXPECT_NEAR(student_t95(10), 2.228139, 1e-5);
  EXPECT_NEAR(student_t95(30), 2.042272, 1e-6);
  EXPECT_NEAR(student_t95(1000), 1.962339, 1e-6);
  EXPECT_DOUBLE_EQ(student_t95(std::numeric_limits<double>::infinity()), kZ95);
}

}  // namespace
}  // namespace gyrorig::calib
