#include "gyrorig/calib/pot_static.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/calib/calib_error.hpp"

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
  EXPECT_THROW(fit_pot_static(t), CalibError);  // flat
  PotStaticTable two;
  two.trial = {1, 1};
  two.angle_deg = {0, 10};
  two.pot_V = {1, 2};
  EXPECT_THROW(fit_pot_static(two), CalibError);  // too few points
  PotStaticTable nan_t = small_table();
  nan_t.pot_V[2] = std::nan("");
  EXPECT_THROW(fit_pot_static(nan_t), CalibError);
  EXPECT_THROW(fit_pot_static(small_table(), 3), CalibError);  // 3 angles, order 3
  EXPECT_THROW(pot_fit_from_line(0.0, 1.0), CalibError);
}

}  // namespace
}  // namespace gyrorig::calib
