#include "gyrorig/calib/cramer_rao.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/calib/line_fit.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

using Eigen::Index;
using Eigen::VectorXd;

// A decaying swing's rate profile, deg/s: what the pendulum drives the gyro through.
VectorXd swing_rate_dps(Index n, double fs_Hz) {
  VectorXd w(n);
  for (Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs_Hz;
    w(i) = 150.0 * std::exp(-0.02 * t) * std::sin(2.0 * M_PI * 0.8 * t) + 3.0;
  }
  return w;
}

TEST(CramerRao, ClosedFormOfTheTwoParameterLine) {
  VectorXd w(4);
  w << 0.0, 1.0, 2.0, 5.0;
  // mean 2; sum of squared deviations 4 + 1 + 0 + 9 = 14.
  const CramerRaoBound b = cramer_rao_kc(w, 0.003, -0.002);
  EXPECT_DOUBLE_EQ(b.kc_sd_V_per_dps, 0.003 / std::sqrt(14.0));
  EXPECT_DOUBLE_EQ(b.kc_sd_rel, 0.003 / std::sqrt(14.0) / 0.002);  // of |Kc|
  EXPECT_DOUBLE_EQ(b.rate_rms_dps, std::sqrt(14.0 / 4.0));
  EXPECT_EQ(b.samples, 4);
  EXPECT_EQ(b.noise_V, 0.003);
  // The intercept is a nuisance: a constant added to the rate moves nothing.
  EXPECT_NEAR(cramer_rao_kc((w.array() + 100.0).matrix(), 0.003, -0.002).kc_sd_V_per_dps,
              b.kc_sd_V_per_dps, 1e-15);
}

// Independently of the formula: the bound is the (Kc, Kc) entry of the inverse of the Fisher
// information J^T J / sigma^2 of the design J = [omega, 1].
TEST(CramerRao, IsTheInverseFisherInformationsScaleEntry) {
  const VectorXd w = swing_rate_dps(3000, 200.0);
  const double sigma = 0.0021;
  Eigen::MatrixXd jac(w.size(), 2);
  jac.col(0) = w;
  jac.col(1).setOnes();
  const Eigen::Matrix2d info = (jac.transpose() * jac) / (sigma * sigma);
  const Eigen::Matrix2d cov = info.inverse();
  const CramerRaoBound b = cramer_rao_kc(w, sigma, 0.002);
  EXPECT_NEAR(b.kc_sd_V_per_dps, std::sqrt(cov(0, 0)), 1e-9 * b.kc_sd_V_per_dps);
}

double ls_slope(const VectorXd& w, const VectorXd& v) {
  return ols_line(line_prefix_sums(w, v, w.mean(), v.mean()).back(), w.mean(), v.mean()).slope;
}

// Least squares is efficient for white Gaussian noise: over 400 draws its spread matches the
// bound within the sample sd's own sampling error, 1 / sqrt(2 (400 - 1)) = 3.5 %, taken at 3
// of those (10.6 %). An estimator that throws half the samples away sits sqrt(2) above it.
TEST(CramerRao, LeastSquaresSpreadOverDrawsMeetsTheBound) {
  const Index n = 2000, draws = 400;
  const double kc = 0.002, zb = 1.23, sigma = 0.004;
  const VectorXd w = swing_rate_dps(n, 200.0);
  const CramerRaoBound b = cramer_rao_kc(w, sigma, kc);
  Eigen::Index half_n = n / 2;
  const VectorXd w_half = Eigen::Map<const VectorXd, 0, Eigen::InnerStride<2>>(w.data(), half_n);
  Rng rng(20);
  VectorXd slopes(draws), slopes_half(draws);
  for (Index d = 0; d < draws; ++d) {
    VectorXd v(n);
    for (Index i = 0; i < n; ++i) v(i) = kc * w(i) + zb + sigma * rng.normal();
    slopes(d) = ls_slope(w, v);
    slopes_half(d) =
        ls_slope(w_half, Eigen::Map<const VectorXd, 0, Eigen::InnerStride<2>>(v.data(), half_n));
  }
  const auto sd = [](const VectorXd& x) {
    return std::sqrt((x.array() - x.mean()).square().sum() / static_cast<double>(x.size() - 1));
  };
  const double tol = 3.0 / std::sqrt(2.0 * static_cast<double>(draws - 1));
  EXPECT_NEAR(sd(slopes) / b.kc_sd_V_per_dps, 1.0, tol);
  EXPECT_NEAR(slopes.mean(), kc, 4.0 * b.kc_sd_V_per_dps / std::sqrt(double(draws)));
  EXPECT_NEAR(sd(slopes_half) / b.kc_sd_V_per_dps, std::sqrt(2.0), std::sqrt(2.0) * tol);
  EXPECT_GT(sd(slopes_half), b.kc_sd_V_per_dps);
}

// The zero-rate Kc's bound, independently: the (Kc, Kc) entry of the inverse information of the
// design [omega, omega^3, 1] in deg/s; and least squares with the cubic beside the line
// reaches it over 400 draws (within 3 sample-sd errors, as above). On a decaying swing omega
// and omega^3 are about 0.9 correlated, so it sits near twice the line's bound.
TEST(CramerRao, TheZeroRateBoundIsTheCubicModelsAndLeastSquaresWithTheCubicMeetsIt) {
  const Index n = 2000, draws = 400;
  const double kc = 0.002, c3 = -2e-10, zb = 1.23, sigma = 0.004;
  const VectorXd w = swing_rate_dps(n, 200.0);
  Eigen::MatrixXd X(n, 3);
  X.col(0) = w;
  X.col(1) = w.array().cube().matrix();
  X.col(2).setOnes();
  const Eigen::Matrix3d cov = (X.transpose() * X).inverse() * sigma * sigma;
  const CramerRaoBound b = cramer_rao_kc(w, sigma, kc);
  EXPECT_NEAR(b.zero_rate_kc_sd_V_per_dps, std::sqrt(cov(0, 0)), 1e-6 * std::sqrt(cov(0, 0)));
  EXPECT_DOUBLE_EQ(b.zero_rate_kc_sd_rel, b.zero_rate_kc_sd_V_per_dps / kc);
  EXPECT_GT(b.zero_rate_kc_sd_V_per_dps, 1.5 * b.kc_sd_V_per_dps);
  Rng rng(21);
  VectorXd slopes(draws);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  for (Index d = 0; d < draws; ++d) {
    VectorXd v(n);
    for (Index i = 0; i < n; ++i) v(i) = kc * w(i) + c3 * X(i, 1) + zb + sigma * rng.normal();
    slopes(d) = qr.solve(v)(0);
  }
  const double sd =
      std::sqrt((slopes.array() - slopes.mean()).square().sum() / static_cast<double>(draws - 1));
  EXPECT_NEAR(sd / b.zero_rate_kc_sd_V_per_dps, 1.0, 3.0 / std::sqrt(2.0 * (draws - 1)));
  // Three distinct rates cannot tell omega^3 from omega: no zero-rate bound, the line's stands.
  VectorXd three(6);
  three << -1.0, 0.0, 1.0, -1.0, 0.0, 1.0;
  const CramerRaoBound t = cramer_rao_kc(three, 0.001, 0.002);
  EXPECT_TRUE(std::isnan(t.zero_rate_kc_sd_V_per_dps));
  EXPECT_GT(t.kc_sd_V_per_dps, 0.0);
}

TEST(CramerRao, RefusesWhatHasNoBound) {
  VectorXd flat = VectorXd::Constant(10, 5.0);
  EXPECT_THROW(cramer_rao_kc(flat, 0.001, 0.002), core::InputError);
  EXPECT_THROW(cramer_rao_kc(VectorXd::LinSpaced(2, 0.0, 1.0), 0.001, 0.002), core::InputError);
  const VectorXd w = VectorXd::LinSpaced(10, 0.0, 9.0);
  EXPECT_THROW(cramer_rao_kc(w, -1.0, 0.002), core::InputError);
  EXPECT_THROW(cramer_rao_kc(w, std::nan(""), 0.002), core::InputError);
  VectorXd bad = w;
  bad(3) = INFINITY;
  EXPECT_THROW(cramer_rao_kc(bad, 0.001, 0.002), core::InputError);
  EXPECT_EQ(cramer_rao_kc(w, 0.001, 0.0).kc_sd_rel, 0.0);
}

}  // namespace
}  // namespace gyrorig::calib
