#include "calibration_bootstrap.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "calib_steps.hpp"

namespace gyrorig::calib {
namespace {

// The fits of a noiseless swing, so the only spread the bootstrap finds is what a test
// injects through the pot slope and ZB errors.
// Bins 0.1 % of Kc wide over Kc +- 20 %: a noiseless swing's own histogram is so narrow that
// per-sample errors would move every replicate's Kc(t) out of it.
Histogram wide_bins(double kc) {
  Histogram h;
  h.bin_rule = "fixed";
  h.bin_width = 1e-3 * kc;
  h.edges = Eigen::VectorXd::LinSpaced(401, 0.8 * kc, 1.2 * kc);
  h.counts.assign(400, 0);
  return h;
}

struct Fixture {
  test::Steps s = test::run_steps(test::noiseless_spec(), 1);
  PaperScale paper = paper_scale(s.gyro.filtered_aligned, s.zero_bias_V, s.ref.omega_dps,
                                 s.options.min_rate_dps, s.swing);
  SwingLineFits lines =
      fit_swing_lines(s.omega_swing, s.gyro.filtered_aligned, s.swing, s.ref.zplp.taps, 1e-4, 1e-8);
  HalfSwingFit half = fit_half_swings(
      {s.gyro.filtered_aligned, s.gyro.raw_aligned, s.ref.angle_deg, s.ref.omega_dps}, s.pendulum,
      s.zero_bias_V, lines.least_squares.intercept, s.fs_Hz, s.options.min_rate_dps);
  PotFit pot = s.ref.pot;
  PotSlopeUncertainty rel;
  double zb_std = 0.0;
  std::string channel = "board_gyro_y";

  BootstrapScales run(int replicates = 400) const {
    return bootstrap_scales(
        {channel, s.swing, s.omega_swing, s.ref.angle_deg, pot, paper, lines, half, rel, zb_std}, 7,
        replicates);
  }
};

TEST(CalibrationBootstrap, PointValuesAreTheFitsAndNoNoiseGivesNoSpread) {
  Fixture f;
  f.pot.from_table = false;
  const BootstrapScales b = f.run();
  EXPECT_EQ(b.histogram_mode.value, f.paper.kc_V_per_dps);
  EXPECT_EQ(b.least_squares.value, f.lines.least_squares.slope);
  EXPECT_EQ(b.total_least_squares.value, f.lines.deming.slope);
  EXPECT_EQ(b.integrated.value, f.half.fit.kc_V_per_dps);
  EXPECT_EQ(b.histogram_mode.method, ScaleMethod::histogram_mode);
  EXPECT_EQ(b.least_squares.method, ScaleMethod::least_squares);
  EXPECT_EQ(b.total_least_squares.method, ScaleMethod::total_least_squares);
  EXPECT_EQ(b.integrated.method, ScaleMethod::integrated);
  const double kc = b.least_squares.value;
  for (const ScaleEstimate* e :
       {&b.histogram_mode, &b.least_squares, &b.total_least_squares, &b.integrated}) {
    EXPECT_LT(e->std_error, 2e-4 * kc) << scale_method_name(e->method);
    EXPECT_EQ(e->uncertainty, "moving-block bootstrap");
  }
  EXPECT_GT(b.integrated_block_length, 0);
}

// Each replicate scales every method's Kc by 1 + r z, z ~ N(0, 1): the standard error is
// r Kc. B = 400 replicates estimate a standard deviation to 1 / sqrt(2 (B - 1)) = 3.5 %, so
// 15 % is over four of those.
TEST(CalibrationBootstrap, APotSlopeErrorScalesEachMethodsStandardError) {
  Fixture f;
  f.pot.from_table = false;
  f.rel = PotSlopeUncertainty{0.03, 0.01, 0.02};
  const BootstrapScales b = f.run();
  const double kc = b.least_squares.value;
  EXPECT_NEAR(b.histogram_mode.std_error, 0.03 * kc, 0.15 * 0.03 * kc);
  EXPECT_NEAR(b.least_squares.std_error, 0.01 * kc, 0.15 * 0.01 * kc);
  EXPECT_NEAR(b.total_least_squares.std_error, 0.01 * kc, 0.15 * 0.01 * kc);
  EXPECT_NEAR(b.integrated.std_error, 0.02 * kc, 0.15 * 0.02 * kc);
}

// Through the coefficient covariance instead, per sample: for a pot that is a straight line
// with only c1 uncertain, every Kc(t) is off by the same dc1 / c1, as above.
TEST(CalibrationBootstrap, APerSampleCoefficientErrorOfALineActsAsOneSlopeError) {
  Fixture f;
  f.pot.coefficients = Eigen::Vector4d(1.65, 0.011, 0.0, 0.0);
  f.pot.coefficient_covariance = Eigen::Vector4d(0.0, 1.1e-4 * 1.1e-4, 0.0, 0.0).asDiagonal();
  f.pot.from_table = true;
  f.paper.histogram = wide_bins(f.paper.kc_V_per_dps);
  const BootstrapScales b = f.run();
  const double kc = b.histogram_mode.value;
  EXPECT_NEAR(b.histogram_mode.std_error, 0.01 * kc, 0.15 * 0.01 * kc);
  EXPECT_LT(b.least_squares.std_error, 2e-4 * kc);  // f.rel carries no slope error for it
}

// The ZB error enters the paper's method only; the other replicates draw the same numbers
// either way, so their standard errors do not move at all.
TEST(CalibrationBootstrap, TheZeroBiasErrorReachesOnlyTheHistogramMode) {
  Fixture f;
  f.pot.from_table = false;
  f.rel = PotSlopeUncertainty{0.0, 0.01, 0.02};
  f.paper.histogram = wide_bins(f.paper.kc_V_per_dps);
  const BootstrapScales without = f.run(100);
  f.zb_std = 1e-3;
  const BootstrapScales with = f.run(100);
  // dzb moves each Kc(t) by dzb / omega, at least 1e-3 / 180 = 0.3 % of Kc: the mode then
  // spreads over more than one 0.1 % bin.
  EXPECT_GT(with.histogram_mode.std_error, without.histogram_mode.std_error + 1e-3 * 1e-3 * 1.9);
  EXPECT_EQ(with.least_squares.std_error, without.least_squares.std_error);
  EXPECT_EQ(with.total_least_squares.std_error, without.total_least_squares.std_error);
  EXPECT_EQ(with.integrated.std_error, without.integrated.std_error);
}

TEST(CalibrationBootstrap, TheStreamFollowsTheChannelsName) {
  Fixture f;
  f.pot.from_table = false;
  f.rel = PotSlopeUncertainty{0.03, 0.01, 0.02};
  const BootstrapScales a = f.run(50), again = f.run(50);
  f.channel = "other_gyro";
  const BootstrapScales other = f.run(50);
  EXPECT_EQ(a.least_squares.std_error, again.least_squares.std_error);
  EXPECT_EQ(a.histogram_mode.std_error, again.histogram_mode.std_error);
  EXPECT_NE(a.least_squares.std_error, other.least_squares.std_error);
}

// The t interval's degrees of freedom: about one per independent block, blocks less one (a
// variance from B blocks has B - 1). The histogram's blocks are block_length samples; the
// lines' are runs of whole half swings (cut at the half swings' ends inside the swing) of
// about as many samples, an even number of them.
TEST(CalibrationBootstrap, DegreesOfFreedomAreTheSwingsBlocksLessOne) {
  Fixture f;
  const BootstrapScales b = f.run(50);
  const auto n_sw = f.s.omega_swing.size();
  const auto blocks = n_sw / f.lines.block_length;
  ASSERT_GT(blocks, 2);
  EXPECT_EQ(b.histogram_mode.dof, static_cast<double>(blocks - 1));
  Eigen::Index units = 1;
  for (const TurningPoint& e : f.half.ends) {
    units += e.index > f.s.swing.begin && e.index < f.s.swing.begin + n_sw;
  }
  // About the block length in whole half swings, rounded up to an even number (whole periods).
  const auto whole = std::max<Eigen::Index>(
      1,
      std::lround(static_cast<double>(f.lines.block_length * units) / static_cast<double>(n_sw)));
  const auto per_block = std::min<Eigen::Index>(whole + whole % 2, units);
  ASSERT_GT(units / per_block, 2);
  for (const ScaleEstimate* e : {&b.least_squares, &b.total_least_squares}) {
    EXPECT_EQ(e->dof, static_cast<double>(units / per_block - 1)) << scale_method_name(e->method);
  }
}

}  // namespace
}  // namespace gyrorig::calib
