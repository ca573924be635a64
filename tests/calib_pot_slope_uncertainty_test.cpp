#include "pot_slope_uncertainty.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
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

// Least squares corrected to zero rate: the linear coefficient b of V = a + b w + c w^3 fitted
// by QR to a gyro V = Kc w against the rate reference w' = w p'(theta) / p'_d(theta) that a pot
// whose coefficients are off by d gives, each coefficient's derivative of b by a central
// difference, and sqrt(J C J') / b: the share of the pot in the zero-rate Kc, computed apart
// from the hat-matrix weights. A decaying swing at a pot with curvature, so that weights
// matter: the line's share differs from it by more than 5 %.
TEST(PotSlopeUncertainty, TheZeroRateShareIsTheCubicFitsOwn) {
  PotFit pot = cubic();
  // The shape uncertain as well as the slope: the local slope's error then varies along the
  // swing, which the two weightings see differently.
  pot.coefficient_covariance = Eigen::Vector4d(1e-8, 1e-12, 1e-14, 1e-15).asDiagonal();
  const Index n = 4000;
  Eigen::VectorXd angle(n), omega(n);
  for (Index i = 0; i < n; ++i) {
    const double t = 0.01 * static_cast<double>(i), A = 40.0 * std::exp(-t / 15.0);
    const double ph = 2.0 * M_PI * 0.76 * t;
    angle(i) = A * std::cos(ph);
    omega(i) = -A * 2.0 * M_PI * 0.76 * std::sin(ph) - A / 15.0 * std::cos(ph);
  }
  const auto slope = [](const Eigen::VectorXd& c, double th) {
    return c(1) + 2.0 * c(2) * th + 3.0 * c(3) * th * th;
  };
  const auto zero_rate_b = [&](const Eigen::VectorXd& c) {
    Eigen::MatrixXd X(n, 3);
    Eigen::VectorXd V(n);
    for (Index i = 0; i < n; ++i) {
      const double w = omega(i) * slope(pot.coefficients, angle(i)) / slope(c, angle(i));
      X.row(i) << 1.0, w, w * w * w;
      V(i) = 2e-3 * omega(i);
    }
    return X.colPivHouseholderQr().solve(V)(1);
  };
  Eigen::VectorXd J(4);
  for (Index j = 0; j < 4; ++j) {
    const double h = 1e-3 * std::sqrt(pot.coefficient_covariance(j, j));
    Eigen::VectorXd up = pot.coefficients, down = pot.coefficients;
    up(j) += h;
    down(j) -= h;
    J(j) = (zero_rate_b(up) - zero_rate_b(down)) / (2.0 * h);
  }
  const double want =
      std::sqrt(J.dot(pot.coefficient_covariance * J)) / zero_rate_b(pot.coefficients);
  Swing sw;
  sw.begin = 0;
  sw.end = n;
  const HalfSwingFit half;
  const auto zero = zero_rate_pot_slope_uncertainty(pot, angle, omega, sw, {}, half, 0.0, {});
  const auto line = pot_slope_uncertainty(pot, angle, omega, sw, {}, half, 0.0);
  // The share takes each sample's slope error relative to the mean slope, not to its own: the
  // pot's local slope varies by about 1 % over +-40 deg here, so they agree to 1 %.
  EXPECT_NEAR(zero.swing / want, 1.0, 0.01);
  EXPECT_GT(std::abs(line.swing / zero.swing - 1.0), 0.05);
}

// The bend's shape beta = k3 / k1^3 against an independent refit: a gyro's exact cubic output
// over a swing, the reference rate perturbed by a pot coefficient error dp (each sample's
// omega times p'(theta) / (p' + dp')(theta), what the perturbed fit would read), the cubic
// refitted by QR. With the covariance dp dp' (one direction) the function's sd is |d beta| /
// beta to first order; dp is small enough (e ~ 1e-5 against b / C ~ 500) that the second
// order is below 1 % of it. A dp that scales the whole slope moves beta by nothing.
double refit_beta_change(const PotFit& pot, const Eigen::VectorXd& dp, const Eigen::VectorXd& th,
                         const Eigen::VectorXd& omega, const Eigen::VectorXd& V) {
  const auto slope = [](const Eigen::VectorXd& c, double t) {
    double s = 0.0, p = 1.0;
    for (Index k = 1; k < c.size(); ++k, p *= t) s += static_cast<double>(k) * c(k) * p;
    return s;
  };
  const auto beta_of = [&](const Eigen::VectorXd& w) {
    Eigen::MatrixXd X(w.size(), 3);
    X.col(0).setOnes();
    X.col(1) = w;
    X.col(2) = w.array().cube().matrix();
    const Eigen::Vector3d c = X.colPivHouseholderQr().solve(V);
    return c(2) / std::pow(c(1), 3);
  };
  Eigen::VectorXd w = omega;
  for (Index i = 0; i < w.size(); ++i) {
    w(i) *= slope(pot.coefficients, th(i)) / slope(pot.coefficients + dp, th(i));
  }
  return beta_of(w) / beta_of(omega) - 1.0;
}

TEST(PotSlopeUncertainty, TheBendsShapeMovesWithThePotsShapeAsARefitSays) {
  const Index n = 4000;
  Eigen::VectorXd th(n), omega(n), V(n);
  for (Index i = 0; i < n; ++i) {
    const double t = 0.005 * static_cast<double>(i), a = 38.0 * std::exp(-0.03 * t);
    th(i) = a * std::cos(4.78 * t);
    omega(i) = -a * 4.78 * std::sin(4.78 * t);
  }
  const double k1 = 0.0019, k3 = 0.002 * k1 / (180.0 * 180.0);
  V = (1.487 + k1 * omega.array() + k3 * omega.array().cube()).matrix();
  Swing sw;
  sw.begin = 0;
  sw.end = n;
  PotFit pot = cubic();
  for (const Eigen::Vector4d& dp :
       {Eigen::Vector4d(0.0, 0.0, 2e-9, 0.0), Eigen::Vector4d(0.0, 1e-8, 0.0, 3e-12)}) {
    pot.coefficient_covariance = dp * dp.transpose();
    const double sd = pot_bend_shape_rel_std(pot, th, omega, sw, k3 / k1);
    const double refit = refit_beta_change(pot, dp, th, omega, V);
    EXPECT_GT(std::abs(refit), 2e-5);  // above the largest e, 1.4e-5: the shape is amplified
    EXPECT_NEAR(sd / std::abs(refit), 1.0, 0.01);
  }
  const Eigen::Vector4d scale =
      1e-4 * cubic().coefficients.cwiseProduct(Eigen::Vector4d(0, 1, 1, 1));
  pot.coefficient_covariance = scale * scale.transpose();
  EXPECT_LT(std::abs(refit_beta_change(pot, scale, th, omega, V)), 1e-9);
  EXPECT_LT(pot_bend_shape_rel_std(pot, th, omega, sw, k3 / k1), 1e-9);
  // A pot given as a line has no shape: nothing reaches beta.
  EXPECT_EQ(pot_bend_shape_rel_std(pot_fit_from_line(0.011, 1.65), th, omega, sw, k3 / k1), 0.0);
}

}  // namespace
}  // namespace gyrorig::calib
