#include "scale_methods.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "calib_steps.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

// Noiseless, so each method is off only by its discretization: the five-point difference
// by (w h)^4 / 30 = 8e-9 at w = 4.4 rad/s, h = 5 ms (the ZPLP's ripple is the same on V and
// on omega and cancels); the integrated form's trapezoid rule by (w h)^2 / 12 = 4e-5 of a half
// swing's integral. 2e-4 holds both with room.
constexpr double kRel = 2e-4;

struct Fits {
  test::Steps s;
  PaperScale paper;
  SwingLineFits lines;
  HalfSwingFit half;
};

Fits fit_all(const test::SyntheticSpec& spec) {
  Fits f{test::run_steps(spec, 1), {}, {}, {}};
  const auto& s = f.s;
  f.paper = paper_scale(s.gyro.filtered_aligned, s.zero_bias_V, s.ref.omega_dps,
                        s.options.min_rate_dps, s.swing);
  f.lines =
      fit_swing_lines(s.omega_swing, s.gyro.filtered_aligned, s.swing, s.ref.zplp.taps, 1e-4, 1e-8);
  f.half = fit_half_swings(
      {s.gyro.filtered_aligned, s.gyro.raw_aligned, s.ref.angle_deg, s.ref.omega_dps}, s.pendulum,
      s.zero_bias_V, f.lines.least_squares.intercept, s.fs_Hz, s.options.min_rate_dps);
  return f;
}

TEST(ScaleMethods, EveryMethodRecoversAKnownScaleFactor) {
  const auto spec = test::noiseless_spec();
  const auto f = fit_all(spec);
  const double kc = spec.gyros[0].kc_V_per_dps, zb = spec.gyros[0].zb_V;
  EXPECT_NEAR(f.lines.least_squares.slope, kc, kRel * kc);
  EXPECT_NEAR(f.lines.least_squares.intercept, zb, 1e-6);
  EXPECT_NEAR(f.lines.deming.slope, kc, kRel * kc);
  EXPECT_DOUBLE_EQ(f.lines.deming_lambda, 1e-4);
  EXPECT_NEAR(f.half.fit.kc_V_per_dps, kc, kRel * kc);
  EXPECT_GE(f.half.end - f.half.begin, 4);
  EXPECT_NEAR(f.paper.kc_V_per_dps, kc, kRel * kc + f.paper.histogram.bin_width);
  EXPECT_EQ(f.paper.pointwise.kc_V_per_dps.size(),
            static_cast<Eigen::Index>(f.paper.pointwise.index.size()));
  EXPECT_LT(std::abs(f.lines.residual.mean()), 1e-12);  // least squares with an intercept
  EXPECT_GE(f.lines.block_length, 2 * f.s.ref.zplp.taps - 1);
  EXPECT_EQ(f.lines.prefix.size(), static_cast<std::size_t>(f.lines.V.size() + 1));
}

// A bias that only the swing sees (a g-sensitive gyro). The integrated form works on the raw
// signals, so its offset column takes the bias whole. The line's intercept sees it through
// the ZPLP, which smears the step at the release into the swing's first second: a deficit of
// under 1e-3 V over under 1 s of a swing longer than 30 s, so within 5e-5 V.
TEST(ScaleMethods, TheSwingsOwnBiasGoesToTheOffsetsNotTheScale) {
  auto spec = test::noiseless_spec();
  spec.gyros[0].swing_bias_V = 2e-3;
  const auto f = fit_all(spec);
  const double kc = spec.gyros[0].kc_V_per_dps, zb = spec.gyros[0].zb_V;
  EXPECT_NEAR(f.half.fit.zero_bias_offset_V, 2e-3, 1e-6);
  EXPECT_NEAR(f.half.fit.kc_V_per_dps, kc, kRel * kc);
  EXPECT_NEAR(f.lines.least_squares.intercept, zb + 2e-3, 5e-5);
}

// The integrated form's beta (its fit of the integral of omega^3 dt on delta theta and T)
// against the same fit done here from the closed-form motion between the same ends. The
// pipeline's omega is the ZPLP-filtered pot rate, whose pass band is 0.18 % low at the swing
// (docs/calibrate.md, step 4), so its cube is 0.55 % low; 1 % holds that. It must differ
// from the line's 3/4 W^2 on a sine: a half swing of a sine gives (2/3) W^2, and the decay
// weighs the two fits' swings differently again.
TEST(ScaleMethods, TheHalfSwingsBetaIsTheirOwnFitOfTheCube) {
  const auto spec = test::noiseless_spec();
  const auto f = fit_all(spec);
  const double fs = f.s.fs_Hz;
  double dd = 0, dT = 0, TT = 0, Jd = 0, JT = 0;
  for (Eigen::Index k = f.half.begin; k < f.half.end; ++k) {
    const double ta = static_cast<double>(f.half.ends[static_cast<std::size_t>(k)].index) / fs;
    const double tb = static_cast<double>(f.half.ends[static_cast<std::size_t>(k + 1)].index) / fs;
    double th_a, th_b, w;
    test::damped_sine(spec, ta, th_a, w);
    test::damped_sine(spec, tb, th_b, w);
    const int steps = 4000;  // Simpson's rule: exact to 1e-12 of the integral here
    double J = 0.0;
    for (int i = 0; i <= steps; ++i) {
      double th;
      test::damped_sine(spec, ta + (tb - ta) * i / steps, th, w);
      J += (i == 0 || i == steps ? 1 : (i % 2 ? 4 : 2)) * w * w * w;
    }
    J *= (tb - ta) / steps / 3.0;
    const double d = th_b - th_a, T = tb - ta;
    dd += d * d;
    dT += d * T;
    TT += T * T;
    Jd += J * d;
    JT += J * T;
  }
  const double expected = (Jd * TT - JT * dT) / (dd * TT - dT * dT);
  const double beta =
      fit_integrated(half_swing_cubes(f.half, f.s.ref.omega_dps, f.s.ref.angle_deg, fs),
                     f.half.begin, f.half.end)
          .kc_V_per_dps;
  EXPECT_NEAR(beta / expected, 1.0, 1e-2);
  const Eigen::VectorXd w = f.s.omega_swing;
  const Eigen::VectorXd dw = (w.array() - w.mean()).matrix();
  const double line_beta = dw.dot(w.array().cube().matrix()) / dw.squaredNorm();
  EXPECT_LT(beta / line_beta, 0.95);
}

TEST(ScaleMethods, TooFewSamplesOrHalfSwingsAboveTheThresholdAreRefused) {
  const auto s = test::run_steps(test::noiseless_spec(), 1);
  EXPECT_THROW(paper_scale(s.gyro.filtered_aligned, s.zero_bias_V, s.ref.omega_dps, 179.9, s.swing),
               core::InputError);
  EXPECT_THROW(fit_half_swings(
                   {s.gyro.filtered_aligned, s.gyro.raw_aligned, s.ref.angle_deg, s.ref.omega_dps},
                   s.pendulum, s.zero_bias_V, s.zero_bias_V, s.fs_Hz, 500.0),
               core::InputError);
}

// The integrated form needs 4 half swings reaching the threshold: with the threshold between
// the peak rates of the 3rd and the 4th half swing (3 reach it) it is refused, between the 4th
// and the 5th (4 reach it) it is fitted. Peaks fall by some 3 % a half swing here, so the
// midpoints are over a deg/s from either peak.
TEST(ScaleMethods, TheIntegratedFormNeedsFourHalfSwingsAboveTheThreshold) {
  const auto s = test::run_steps(test::noiseless_spec(), 1);
  const auto& tps = s.pendulum.turning_points;
  ASSERT_GE(tps.size(), 6u);
  std::vector<double> peak;
  for (std::size_t k = 0; k + 1 < tps.size(); ++k) {
    peak.push_back(s.ref.omega_dps.segment(tps[k].index, tps[k + 1].index - tps[k].index + 1)
                       .cwiseAbs()
                       .maxCoeff());
  }
  const auto fit = [&](double min_rate) {
    return fit_half_swings(
        {s.gyro.filtered_aligned, s.gyro.raw_aligned, s.ref.angle_deg, s.ref.omega_dps}, s.pendulum,
        s.zero_bias_V, s.zero_bias_V, s.fs_Hz, min_rate);
  };
  EXPECT_THROW(fit(0.5 * (peak[2] + peak[3])), core::InputError);
  const HalfSwingFit four = fit(0.5 * (peak[3] + peak[4]));
  EXPECT_EQ(four.end - four.begin, 4);
}

}  // namespace
}  // namespace gyrorig::calib
