#include "pot_slope_uncertainty.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyrorig::calib {
namespace {

using Eigen::Index;

PotFit cubic() {
  PotFit p;
  p.order = 3;
  p.coefficients = Eigen::Vector4d(1.65, 0.011, 1e-6, -2e-8);
  p.coefficient_covariance = Eigen::Vector4d(1e-8, 1e-10, 1e-14, 1e-18).asDiagonal();
  p.from_table = true;
  return p;
}

// g_k = k E_w[theta^(k-1)] with theta = (1, 2), w = (1, 3).
TEST(PotSlopeUncertainty, LocalSlopeGradientIsTheWeightedMeanOfThePowers) {
  const Eigen::VectorXd g = local_slope_gradient(cubic(), {1.0, 2.0}, {1.0, 3.0});
  EXPECT_EQ(g(0), 0.0);
  EXPECT_DOUBLE_EQ(g(1), 1.0);
  EXPECT_DOUBLE_EQ(g(2), 2.0 * (1.0 + 3.0 * 2.0) / 4.0);
  EXPECT_DOUBLE_EQ(g(3), 3.0 * (1.0 + 3.0 * 4.0) / 4.0);
}

// The secant of theta^j over [a, b] is (b^j - a^j) / (b - a): 1, a + b, a^2 + ab + b^2.
TEST(PotSlopeUncertainty, SecantGradientOfOneHalfSwing) {
  HalfSwingFit half;
  half.ends = {TurningPoint{0, 0.0, 0.0}, TurningPoint{1, 0.0, 0.0}};
  half.begin = 0;
  half.end = 1;
  const Eigen::Vector2d angle(-30.0, 20.0);
  const Eigen::VectorXd g = secant_slope_gradient(cubic(), angle, half);
  EXPECT_DOUBLE_EQ(g(1), 1.0);
  EXPECT_DOUBLE_EQ(g(2), -10.0);
  EXPECT_DOUBLE_EQ(g(3), 900.0 - 600.0 + 400.0);
}

// A straight line's local slope is c1 everywhere, so every method carries sqrt(C11) / |c1|
// whatever it weights; a pot given as a line carries the stated uncertainty.
TEST(PotSlopeUncertainty, ALineGivesEveryMethodItsSlopesRelativeError) {
  PotFit line;
  line.coefficients = Eigen::Vector2d(1.65, 0.011);
  line.coefficient_covariance = Eigen::Vector2d(1e-8, 4e-10).asDiagonal();
  line.from_table = true;
  const Eigen::VectorXd angle = Eigen::VectorXd::LinSpaced(100, -40.0, 40.0);
  const Eigen::VectorXd omega = Eigen::VectorXd::LinSpaced(100, 50.0, 150.0);
  Swing sw;
  sw.begin = 10;
  sw.end = 90;
  HalfSwingFit half;
  half.ends = {TurningPoint{5, 0.0, 0.0}, TurningPoint{50, 0.0, 0.0}, TurningPoint{95, 0.0, 0.0}};
  half.begin = 0;
  half.end = 2;
  const auto u = pot_slope_uncertainty(line, angle, omega, sw, {20, 30, 40}, half, 0.5);
  const double expected = 2e-5 / 0.011;
  EXPECT_NEAR(u.swing, expected, 1e-12);
  EXPECT_NEAR(u.pointwise, expected, 1e-12);
  EXPECT_NEAR(u.half_swings, expected, 1e-12);
  line.from_table = false;
  const auto given = pot_slope_uncertainty(line, angle, omega, sw, {20}, half, 0.003);
  EXPECT_EQ(given.swing, 0.003);
  EXPECT_EQ(given.pointwise, 0.003);
  EXPECT_EQ(given.half_swings, 0.003);
}

}  // namespace
}  // namespace gyrorig::calib
