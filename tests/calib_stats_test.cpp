#include "gyrorig/calib/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/calib/distributions.hpp"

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

// The 95 % point against R's qt(0.975, df) to its 16 digits, and the normal's in the limit;
// the Cornish-Fisher series this replaces was 11 % low at 1 dof, 0.12 % at 3 and 4e-6 at 10.
TEST(Stats, StudentT95AgainstTables) {
  EXPECT_NEAR(student_t95(1), 12.70620473617471, 1e-12 * 12.7);
  EXPECT_NEAR(student_t95(3), 3.182446305284263, 1e-12 * 3.18);
  EXPECT_NEAR(student_t95(10), 2.228138851986274, 1e-12 * 2.23);
  EXPECT_NEAR(student_t95(30), 2.042272456301238, 1e-12 * 2.04);
  EXPECT_EQ(student_t95(std::numeric_limits<double>::infinity()), kZ95);
  EXPECT_EQ(normal_quantile(0.975), kZ95);
  // Large dof: z + (z^3 + z) / (4 dof), the next term (dof^-2) below 1e-17.
  EXPECT_NEAR(student_t95(1e9), kZ95 + (kZ95 * kZ95 + 1.0) * kZ95 / 4e9, 1e-12 * kZ95);
  // Welch-Satterthwaite gives fractional dof: between its neighbours.
  EXPECT_LT(student_t95(3.5), student_t95(3));
  EXPECT_GT(student_t95(3.5), student_t95(4));
}

}  // namespace
}  // namespace gyrorig::calib
