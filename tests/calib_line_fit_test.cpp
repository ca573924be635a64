#include "gyrorig/calib/line_fit.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>

#include "gyrorig/calib/bootstrap.hpp"

namespace gyrorig::calib {
namespace {

TEST(LineFit, OlsAgainstClosedForm) {
  Eigen::VectorXd x(4), y(4);
  x << 0, 1, 2, 3;
  y << 1, 3, 4, 8;
  // mean x 1.5, mean y 4; Sxx = 5, Sxy = (-1.5)(-3) + (-0.5)(-1) + 0 + 1.5 * 4 = 11.
  const auto p = line_prefix_sums(x, y, 10.0, -3.0);  // any shift gives the same line
  const Line l = ols_line(p.back(), 10.0, -3.0);
  EXPECT_NEAR(l.slope, 11.0 / 5.0, 1e-12);
  EXPECT_NEAR(l.intercept, 4.0 - 2.2 * 1.5, 1e-12);
  // SSE = Syy - Sxy^2 / Sxx = 26 - 24.2 = 1.8; SE = sqrt(1.8 / 2 / 5).
  EXPECT_NEAR(ols_slope_naive_std_error(p.back()), std::sqrt(0.18), 1e-12);
  // Prefix differences give the sums of a sub-range.
  const Line part = ols_line(p[4] - p[1], 10.0, -3.0);  // samples 1..3: (1,3),(2,4),(3,8)
  EXPECT_NEAR(part.slope, 2.5, 1e-12);
}

TEST(LineFit, DemingIsTotalLeastSquaresOfTheScaledVariables) {
  // Independent computation: scale x by sqrt(lambda) so both errors have the same variance,
  // take the principal direction of the centred cloud (SVD), scale back.
  Rng rng(8);
  const Eigen::Index n = 500;
  Eigen::VectorXd x(n), y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double xi = 100.0 * std::sin(0.05 * static_cast<double>(i));
    x(i) = xi + 3.0 * rng.normal();
    y(i) = 1.5 - 0.002 * xi + 0.004 * rng.normal();
  }
  for (double lambda : {1e-7, 1.7e-6, 1e-4}) {
    const Line d = deming_line(line_prefix_sums(x, y, 0, 0).back(), lambda);
    Eigen::MatrixXd M(n, 2);
    M.col(0) = (x.array() - x.mean()) * std::sqrt(lambda);
    M.col(1) = y.array() - y.mean();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinV);
    const Eigen::Vector2d v = svd.matrixV().col(0);
    const double slope = v(1) / v(0) * std::sqrt(lambda);
    EXPECT_NEAR(d.slope, slope, 1e-9 * std::abs(slope)) << lambda;
    EXPECT_NEAR(d.intercept, y.mean() - slope * x.mean(), 1e-9);
  }
}

TEST(LineFit, DemingLimitsAndErrorsInVariables) {
  Rng rng(12);
  const Eigen::Index n = 20000;
  Eigen::VectorXd x(n), y(n);
  const double sx = 20.0,
               sy = 0.01;  // a very noisy reference: OLS attenuates by 1 / (1 + 400/5000)
  for (Eigen::Index i = 0; i < n; ++i) {
    const double xi = 100.0 * std::sin(0.01 * static_cast<double>(i));
    x(i) = xi + sx * rng.normal();
    y(i) = 1.5 + 0.002 * xi + sy * rng.normal();
  }
  const LineSums s = line_prefix_sums(x, y, 0, 0).back();
  const Line ols = ols_line(s);
  const Line inf = deming_line(s, std::numeric_limits<double>::infinity());
  EXPECT_EQ(ols.slope, inf.slope);
  EXPECT_NEAR(deming_line(s, 1e12).slope, ols.slope, 1e-9 * std::abs(ols.slope));
  // lambda -> 0: the regression of x on y, inverted.
  const LineSums swapped = line_prefix_sums(y, x, 0, 0).back();
  EXPECT_NEAR(deming_line(s, 1e-15).slope, 1.0 / ols_line(swapped).slope, 1e-6 * 0.002);
  // With the true error ratio Deming is consistent where OLS is attenuated by var_x / (var_x
  // + sx^2) = 5000 / 5400: 7.4 % low. Sampling sd of both slopes here ~0.2 %.
  const Line dem = deming_line(s, sy * sy / (sx * sx));
  EXPECT_NEAR(ols.slope / 0.002, 5000.0 / 5400.0, 0.01);
  EXPECT_NEAR(dem.slope / 0.002, 1.0, 0.01);
}

}  // namespace
}  // namespace gyrorig::calib
