#include "gyrorig/calib/zero_rate_scale.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include "calib_synthetic.hpp"
#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

// A decaying swing of 150 deg/s, 200 Hz for 40 s.
Eigen::VectorXd swing_dps() {
  Eigen::VectorXd w(8000);
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    const double t = static_cast<double>(i) / 200.0;
    w(i) = 150.0 * std::exp(-0.04 * t) * std::sin(2.0 * std::numbers::pi * 0.76 * t);
  }
  return w;
}

// The line's slope over the same samples, by ordinary least squares.
double line_slope(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  const Eigen::VectorXd dx = (x.array() - x.mean()).matrix();
  return dx.dot(y) / dx.squaredNorm();
}

TEST(ZeroRateScale, ACubicIsFoundAndTheLineCorrectedToTheSlopeAtZeroRate) {
  // The IDG-500 preset's bend: 1 % of 500 deg/s full scale, k = 0.01 / 0.4 / 500^2.
  const double kc = -0.83e-3, c = kc * 0.01 / 0.4 / (500.0 * 500.0);
  const Eigen::VectorXd w = swing_dps();
  Rng rng(3);
  Eigen::VectorXd V(w.size());
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    V(i) = 1.35 + kc * w(i) + c * w(i) * w(i) * w(i) + 2e-5 * rng.normal();
  }
  const double slope = line_slope(w, V);
  const ZeroRateScale z = zero_rate_scale(w, V, slope, 0);
  EXPECT_NEAR(z.cubic_V_per_dps3, c, 0.01 * std::abs(c));
  EXPECT_GT(std::abs(z.cubic_t_value), 50.0);
  // The line is off by about 0.1 %, and the correction brings it back to Kc within 4 SE.
  EXPECT_GT(z.slope_shift_pct, 0.05);
  EXPECT_NEAR(slope * z.correction.factor, kc, 4.0 * std::abs(kc) * z.correction.rel_std);
  EXPECT_LT(z.correction.rel_std, 1e-4);
  EXPECT_EQ(z.correction.min, z.correction.max);
}

TEST(ZeroRateScale, AStraightGyroGetsAFactorOfOneWithinItsUncertainty) {
  const Eigen::VectorXd w = swing_dps();
  Rng rng(5);
  Eigen::VectorXd V(w.size());
  for (Eigen::Index i = 0; i < w.size(); ++i) V(i) = 1.5 + 2e-3 * w(i) + 1e-3 * rng.normal();
  const ZeroRateScale z = zero_rate_scale(w, V, line_slope(w, V), 0);
  EXPECT_NEAR(z.correction.factor, 1.0, 4.0 * z.correction.rel_std);
  EXPECT_LT(std::abs(z.cubic_t_value), 4.0);
}

// White noise: Newey-West's standard error is the textbook OLS one (Var c = sigma^2 (X'X)^-1),
// and with correlated noise (a moving sum of 9) the lags bring it to the noise's long-run
// variance, 9 times the white one's per sample, where the plain formula gives 1.
TEST(ZeroRateScale, TheStandardErrorFollowsTheNoisesCorrelation) {
  const Eigen::VectorXd w = swing_dps();
  Rng rng(7);
  const Eigen::Index n = w.size();
  Eigen::VectorXd white(n + 8), V(n), Vc(n);
  for (auto& e : white) e = 1e-3 * rng.normal();
  for (Eigen::Index i = 0; i < n; ++i) {
    V(i) = 2e-3 * w(i) + white(i);
    Vc(i) = 2e-3 * w(i) + white.segment(i, 9).sum() / 3.0;  // variance 9 / 9 = 1 x white's
  }
  Eigen::MatrixXd X(n, 3);
  X.col(0).setOnes();
  X.col(1) = w / w.cwiseAbs().maxCoeff();
  X.col(2) = X.col(1).array().cube().matrix();
  const Eigen::Matrix3d XtX = X.transpose() * X;
  const double ols_var_c = 1e-6 * XtX.inverse()(2, 2);
  const ZeroRateScale z = zero_rate_scale(w, V, line_slope(w, V), 0);
  const ZeroRateScale zc = zero_rate_scale(w, Vc, line_slope(w, Vc), 40);
  // rel_std / |t| recovers |beta| se_c / (peak slope factor) up to c's own value: compare the
  // two runs' standard errors of c through c / t.
  const double se_white = std::abs(z.cubic_V_per_dps3 / z.cubic_t_value);
  const double se_corr = std::abs(zc.cubic_V_per_dps3 / zc.cubic_t_value);
  const double peak3 = std::pow(w.cwiseAbs().maxCoeff(), 3);
  EXPECT_NEAR(se_white * peak3, std::sqrt(ols_var_c), 0.03 * std::sqrt(ols_var_c));
  EXPECT_NEAR(se_corr / se_white, 3.0, 0.45);  // sqrt(9) within the HAC estimate's scatter
}

TEST(ZeroRateScale, TooFewSamplesOrNoRateIsRefused) {
  EXPECT_THROW(zero_rate_scale(Eigen::VectorXd::Ones(5), Eigen::VectorXd::Ones(5), 1.0, 0),
               core::InputError);
  EXPECT_THROW(zero_rate_scale(Eigen::VectorXd::Zero(50), Eigen::VectorXd::Ones(50), 1.0, 0),
               core::InputError);
}

// The bend corrected by each method's own weighting of the swing, checked against the same
// recording without the bend (same seed, same noise, no ADC step): with zero_rate_scale both
// give Kc minus the noise's own spurious cubic times the method's beta, the same number, so
// every method must agree with its straight twin. What is left is the bend entering through
// the true rate but corrected through the pot's (its noise, 1e-5 V here, over a 0.1 % bend:
// below 1e-6 of Kc); 1e-5 holds it. With the line's beta for all, as before, the integrated
// Kc was 2e-4 low (its half swings weigh the swing's large rates less than the line does) and
// the histogram mode 1.2e-3 low (its mode sits at the low rates where the decaying swing
// spends its time).
TEST(ZeroRateScale, EachMethodIsCorrectedByItsOwnWeightOfTheSwing) {
  test::SyntheticSpec straight;
  straight.lsb_V = 0.0;
  straight.pot_noise_V = 1e-5;
  straight.static_trial_noise_V = 1e-6;
  straight.gyros[0].noise_V = 1e-4;
  test::SyntheticSpec bent = straight;
  const double kc = straight.gyros[0].kc_V_per_dps;
  bent.gyros[0].cubic_V_per_dps3 = kc * 0.01 / 0.4 / (500.0 * 500.0);
  CalibrationOptions opt;
  opt.zero_rate_scale = true;
  opt.bootstrap_replicates = 20;
  const auto a = calibrate(test::make_synthetic(straight, 4).input, opt).gyros[0];
  const auto b = calibrate(test::make_synthetic(bent, 4).input, opt).gyros[0];
  EXPECT_GT(b.nonlinearity.slope_shift_pct, 0.1);  // the line alone is 0.1 % off
  const std::pair<const ScaleEstimate*, const ScaleEstimate*> pairs[] = {
      {&a.least_squares, &b.least_squares},
      {&a.total_least_squares, &b.total_least_squares},
      {&a.integrated, &b.integrated},
      {&a.histogram_mode, &b.histogram_mode}};
  for (const auto& [s, c] : pairs) {
    EXPECT_NEAR(c->value / s->value - 1.0, 0.0, 1e-5) << scale_method_name(c->method);
  }
}

// The IDG-500 preset's bend (1 % of 500 deg/s) on the synthetic rig with an exactly known
// pot slope, so the swing's noise (about 0.01 %) is all the interval holds: the line's Kc is
// about 0.1 % high and its interval misses the zero-rate truth nearly always; the default,
// zero_rate_scale, the corrected Kc covers it in at least 90 of 100 seeds (an honest 95 %
// interval falls below that in 1.7 % of runs).
TEST(ZeroRateScaleMonteCarlo, TheOptionCorrectsTheBendAndItsIntervalsCover) {
  test::SyntheticSpec spec;
  spec.static_trial_noise_V = 1e-6;
  const double kc = spec.gyros[0].kc_V_per_dps;
  spec.gyros[0].cubic_V_per_dps3 = kc * 0.01 / 0.4 / (500.0 * 500.0);
  int covered_line = 0, covered_zero_rate = 0;
  for (int s = 1; s <= 100; ++s) {
    CalibrationOptions opt;
    opt.seed = static_cast<std::uint64_t>(7000 + s);
    opt.zero_rate_scale = false;
    const auto in = test::make_synthetic(spec, static_cast<std::uint64_t>(s)).input;
    const auto line = calibrate(in, opt).gyros[0].least_squares;
    opt.zero_rate_scale = true;
    const auto zero_rate = calibrate(in, opt).gyros[0].least_squares;
    covered_line += line.ci95_lo <= kc && kc <= line.ci95_hi;
    covered_zero_rate += zero_rate.ci95_lo <= kc && kc <= zero_rate.ci95_hi;
  }
  std::printf("coverage of the zero-rate Kc: line %d, zero_rate_scale %d of 100\n", covered_line,
              covered_zero_rate);
  EXPECT_LT(covered_line, 10);
  EXPECT_GE(covered_zero_rate, 90);
}

}  // namespace
}  // namespace gyrorig::calib
