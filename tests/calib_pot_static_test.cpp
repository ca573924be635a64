#include "gyrorig/calib/pot_static.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

// Two trials at three angles, by hand: x = -10, 0, 10 twice; y as below.
PotStaticTable small_table() {
  PotStaticTable t;
  t.trial = {1, 1, 1, 2, 2, 2};
  t.angle_deg = {-10, 0, 10, -10, 0, 10};
  t.pot_V = {1.00, 1.52, 2.02, 1.02, 1.50, 2.00};
  t.pot_std_V = {0.001, 0.002, 0.001, 0.003, 0.001, 0.001};
  return t;
}

TEST(PotStatic, LineAgainstClosedForm) {
  const PotFit f = fit_pot_static(small_table());
  // mean x = 0, mean y = 9.06 / 6 = 1.51; Sxx = 4 * 100 = 400;
  // Sxy = -10 (1.00 + 1.02) + 10 (2.02 + 2.00) = 20.0 -> slope 0.05, offset 1.51.
  EXPECT_NEAR(f.slope_V_per_deg, 0.05, 1e-14);
  EXPECT_NEAR(f.offset_V, 1.51, 1e-14);
  // Residuals: -0.01, 0.01, 0.01, 0.01, -0.01, -0.01 -> SSE 6e-4; Syy = SSE + slope^2 Sxx.
  const double sse = 6e-4, syy = sse + 0.05 * 0.05 * 400;
  EXPECT_NEAR(f.r2, 1.0 - sse / syy, 1e-12);
  EXPECT_NEAR(f.residual_std_V, std::sqrt(sse / 4.0), 1e-12);
  EXPECT_NEAR(f.slope_std_error_V_per_deg, std::sqrt(sse / 4.0 / 400.0), 1e-12);
  // Per-angle std across trials: |1.00-1.02|/sqrt(2) at every angle.
  EXPECT_NEAR(f.max_std_V, 0.02 / std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(f.max_hold_std_V, 0.003);
  // Per-angle means 1.01, 1.51, 2.01 lie on the line: no nonlinearity.
  EXPECT_NEAR(f.nonlinearity_pct_fs, 0.0, 1e-9);
  EXPECT_EQ(f.n_trials, 2);
  EXPECT_EQ(f.n_angles, 3);
}

TEST(PotStatic, NonlinearityAndHigherOrderFit) {
  // V = 1.5 + 0.01 a + 2e-5 a^2 over -40..40: a parabola the quadratic fit recovers exactly.
  PotStaticTable t;
  for (int a = -40; a <= 40; a += 10) {
    t.trial.push_back(1);
    t.angle_deg.push_back(a);
    t.pot_V.push_back(1.5 + 0.01 * a + 2e-5 * a * a);
  }
  const PotFit lin = fit_pot_static(t, 1);
  // The line through a symmetric parabola: slope 0.01, offset 1.5 + 2e-5 * mean(a^2).
  EXPECT_NEAR(lin.slope_V_per_deg, 0.01, 1e-14);
  const double mean_a2 = (2 * (1600 + 900 + 400 + 100)) / 9.0;
  EXPECT_NEAR(lin.offset_V, 1.5 + 2e-5 * mean_a2, 1e-13);
  // Largest deviation at +-40: 2e-5 (1600 - mean a^2); span 0.8 V.
  EXPECT_NEAR(lin.nonlinearity_pct_fs, 100.0 * 2e-5 * (1600 - mean_a2) / 0.8, 1e-9);
  const PotFit quad = fit_pot_static(t, 2);
  EXPECT_NEAR(quad.coefficients(0), 1.5, 1e-12);
  EXPECT_NEAR(quad.coefficients(1), 0.01, 1e-13);
  EXPECT_NEAR(quad.coefficients(2), 2e-5, 1e-15);
  EXPECT_NEAR(quad.r2, 1.0, 1e-12);
  // The inverse of the quadratic: exact round trip; the linear inverse is off by the curvature.
  for (double a : {-35.0, -3.0, 0.0, 12.5, 39.0}) {
    const double v = 1.5 + 0.01 * a + 2e-5 * a * a;
    EXPECT_NEAR(pot_angle_deg(quad, v), a, 1e-9);
    EXPECT_NEAR(pot_deg_per_V(quad, v), 1.0 / (0.01 + 4e-5 * a), 1e-6);
  }
  EXPECT_GT(std::abs(pot_angle_deg(lin, 1.5 + 0.01 * 39 + 2e-5 * 39 * 39) - 39.0), 0.5);
}

TEST(PotStatic, AutoOrderAndCoefficientCovariance) {
  // Nine angles, two trials, a cubic bend and repeatable scatter.
  PotStaticTable t;
  const double scatter[] = {1e-3, -2e-3, 0.5e-3, 1.5e-3, -1e-3, 2e-3, -0.5e-3, 0.0, -1.5e-3};
  for (int trial = 1; trial <= 2; ++trial) {
    for (int i = 0; i < 9; ++i) {
      const double a = -40.0 + 10.0 * i;
      t.trial.push_back(trial);
      t.angle_deg.push_back(a);
      t.pot_V.push_back(1.6 + 0.03 * a + 4e-7 * a * a * a + (trial == 1 ? 1 : -0.7) * scatter[i]);
    }
  }
  const PotFit f = fit_pot_static(t, 0);
  EXPECT_EQ(f.order, 3);
  EXPECT_NE(f.order_rule.find("auto"), std::string::npos);
  // Independent computation: the normal equations in plain powers of the angle.
  Eigen::MatrixXd X(18, 4);
  Eigen::VectorXd y(18);
  for (int i = 0; i < 18; ++i) {
    for (int k = 0; k < 4; ++k) X(i, k) = std::pow(t.angle_deg[i], k);
    y(i) = t.pot_V[i];
  }
  const Eigen::MatrixXd XtX = X.transpose() * X;
  const Eigen::VectorXd c = XtX.ldlt().solve(X.transpose() * y);
  const double s2 = (y - X * c).squaredNorm() / (18 - 4);
  const Eigen::MatrixXd cov = XtX.inverse() * s2;
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(f.coefficients(k), c(k), 1e-9 * std::max(1e-6, std::abs(c(k))));
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(f.coefficient_covariance(k, j), cov(k, j),
                  1e-6 * std::sqrt(cov(k, k) * cov(j, j)));
    }
  }
  // The slope at 0 deg is c1: its relative uncertainty through the gradient (0, 1, 0, 0).
  Eigen::VectorXd g = Eigen::VectorXd::Zero(4);
  g(1) = 1.0;
  EXPECT_NEAR(pot_slope_rel_std(f, g), std::sqrt(cov(1, 1)) / c(1), 1e-9);
  // Fewer than six angles: the line.
  PotStaticTable five;
  for (int i = 0; i < 5; ++i) {
    five.trial.push_back(1);
    five.angle_deg.push_back(-20.0 + 10.0 * i);
    five.pot_V.push_back(1.6 + 0.03 * five.angle_deg.back() + scatter[i]);
  }
  EXPECT_EQ(fit_pot_static(five, 0).order, 1);
  // The line's covariance is the textbook one: var(slope) = s^2 / Sxx.
  const PotFit line = fit_pot_static(small_table(), 1);
  EXPECT_NEAR(line.coefficient_covariance(1, 1), 6e-4 / 4.0 / 400.0, 1e-15);
  EXPECT_NEAR(pot_slope_rel_std(line, Eigen::Vector2d(0.0, 1.0)),
              line.slope_std_error_V_per_deg / line.slope_V_per_deg, 1e-12);
}

TEST(PotStatic, InverseOfTheLine) {
  const PotFit f = pot_fit_from_line(0.011, 1.65);
  Eigen::VectorXd v(3);
  v << 1.65, 1.76, 1.21;
  const Eigen::VectorXd a = pot_angles_deg(f, v);
  EXPECT_NEAR(a(0), 0.0, 1e-12);
  EXPECT_NEAR(a(1), 10.0, 1e-12);
  EXPECT_NEAR(a(2), -40.0, 1e-12);
  EXPECT_FALSE(f.from_table);
}

TEST(PotStatic, RejectsBadTables) {
  PotStaticTable t = small_table();
  t.pot_V = {1.5, 1.5, 1.5, 1.5, 1.5, 1.5};
  EXPECT_THROW(fit_pot_static(t), core::InputError);  // flat
  PotStaticTable two;
  two.trial = {1, 1};
  two.angle_deg = {0, 10};
  two.pot_V = {1, 2};
  EXPECT_THROW(fit_pot_static(two), core::InputError);  // too few points
  PotStaticTable nan_t = small_table();
  nan_t.pot_V[2] = std::nan("");
  EXPECT_THROW(fit_pot_static(nan_t), core::InputError);
  EXPECT_THROW(fit_pot_static(small_table(), 3), core::InputError);  // 3 angles, order 3
  EXPECT_THROW(pot_fit_from_line(0.0, 1.0), core::InputError);
}

// Angles not centred on zero: the offset is the line's value at 0 deg, not at the mean angle.
TEST(PotStatic, OffsetOfAnUncentredTable) {
  PotStaticTable t;
  t.trial = {1, 1, 1, 2, 2, 2};
  t.angle_deg = {0, 10, 20, 0, 10, 20};
  for (double a : t.angle_deg) t.pot_V.push_back(1.0 + 0.05 * a);
  const PotFit f = fit_pot_static(t);
  EXPECT_NEAR(f.slope_V_per_deg, 0.05, 1e-14);
  EXPECT_NEAR(f.offset_V, 1.0, 1e-13);
}

}  // namespace
}  // namespace gyrorig::calib
