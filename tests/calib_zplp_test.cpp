#include "gyrorig/calib/zplp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {
namespace {

using core::kPi;

TEST(Zplp, KaiserDesignParameters) {
  const ZplpDesign d = design_zplp(200.0, 4.0, 8.0, 60.0);
  // Kaiser: beta = 0.1102 (60 - 8.7) = 5.65326; order (60 - 7.95) / (2.285 * 2 pi 4 / 200)
  // = 181.27 -> 182 (even), 183 taps; scipy.signal.kaiserord(60, 4 / 100) gives the same.
  EXPECT_NEAR(d.kaiser_beta, 5.65326, 1e-9);
  EXPECT_EQ(d.taps, 183);
  EXPECT_EQ(d.pad_length, 3 * 183);
  EXPECT_DOUBLE_EQ(d.ideal_cutoff_Hz, 6.0);
  EXPECT_NEAR(d.h.sum(), 1.0, 1e-14);
  for (Eigen::Index k = 0; k < d.taps; ++k) EXPECT_NEAR(d.h(k), d.h(d.taps - 1 - k), 1e-16);
  // The 21..50 dB branch: beta = 0.5842 (40 - 21)^0.4 + 0.07886 (40 - 21).
  EXPECT_NEAR(design_zplp(200.0, 4.0, 8.0, 40.0).kaiser_beta,
              0.5842 * std::pow(19.0, 0.4) + 0.07886 * 19.0, 1e-12);
}

TEST(Zplp, FrequencyResponseMeetsTheSpecification) {
  const ZplpDesign d = design_zplp(200.0, 4.0, 8.0, 60.0);
  // A window design has about equal ripple delta = 10^(-A/20) = 1e-3 in both bands. Scaling
  // to unit DC gain can move the pass band's reference by delta, so it stays within 2 delta of
  // 1; the stop band within 1.25 delta (A - 2 dB: Kaiser's formulas are empirical).
  const double delta = 1e-3;
  for (double f = 0.0; f <= 4.0; f += 0.01) {
    EXPECT_NEAR(std::abs(fir_response(d.h, f, 200.0)), 1.0, 2.0 * delta) << f;
  }
  for (double f = 8.0; f <= 100.0; f += 0.05) {
    EXPECT_LT(std::abs(fir_response(d.h, f, 200.0)), 1.25 * delta) << f;
  }
  // Linear phase: the one-pass phase is -w (taps - 1) / 2 in the pass band.
  const auto H = fir_response(d.h, 1.0, 200.0);
  const double expected = -2.0 * kPi * 1.0 / 200.0 * 91.0;
  EXPECT_NEAR(std::remainder(std::arg(H) - expected, 2.0 * kPi), 0.0, 1e-9);
}

TEST(Zplp, FirFilterEqualsDirectConvolution) {
  Rng rng(2);
  Eigen::VectorXd h(7), x(60);
  for (auto& v : h) v = rng.normal();
  for (auto& v : x) v = rng.normal();
  const double x0 = 0.3;
  const Eigen::VectorXd y = fir_filter(h, x, x0);
  for (Eigen::Index n = 0; n < x.size(); ++n) {
    double s = 0.0;
    for (Eigen::Index k = 0; k < h.size(); ++k) s += h(k) * (n - k >= 0 ? x(n - k) : x0);
    EXPECT_NEAR(y(n), s, 1e-12);
  }
}

TEST(Zplp, ZeroPhaseInteriorIsTheAutocorrelationKernel) {
  // Away from the ends forward-backward filtering is convolution with sum_k h_k h_k+m.
  const ZplpDesign d = design_zplp(200.0, 10.0, 20.0, 50.0);
  Rng rng(4);
  Eigen::VectorXd x(2000);
  for (auto& v : x) v = rng.normal();
  const Eigen::VectorXd y = zero_phase_filter(d, x);
  const Eigen::VectorXd g = zero_phase_kernel(d);
  const Eigen::Index half = d.taps - 1;
  for (Eigen::Index n = 3 * d.taps; n < x.size() - 3 * d.taps; n += 37) {
    double s = 0.0;
    for (Eigen::Index m = -half; m <= half; ++m) s += g(m + half) * x(n - m);
    EXPECT_NEAR(y(n), s, 1e-12);
  }
  EXPECT_NEAR(g.sum(), 1.0, 1e-13);
}

TEST(Zplp, SinesPassWithZeroPhaseAndGainSquared) {
  const double fs = 200.0;
  const ZplpDesign d = design_zplp(fs, 4.0, 8.0, 60.0);
  const Eigen::Index n = 4000;
  for (double f : {0.7, 2.1, 15.0}) {
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i)
      x(i) = std::sin(2.0 * kPi * f * static_cast<double>(i) / fs + 0.3);
    const Eigen::VectorXd y = zero_phase_filter(d, x);
    const double g2 = std::norm(fir_response(d.h, f, fs));
    for (Eigen::Index i = 1000; i < 3000; i += 13) EXPECT_NEAR(y(i), g2 * x(i), 1e-9) << f;
  }
}

TEST(Zplp, OddReflectionKeepsStraightLinesExactToTheEnds) {
  // A symmetric unit-DC-gain filter passes a straight line; odd reflection extends a line as
  // the same line, so the ends are exact too (scipy's filtfilt, padtype 'odd', likewise).
  const ZplpDesign d = design_zplp(200.0, 4.0, 8.0, 60.0);
  Eigen::VectorXd x(1000);
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = 2.0 - 0.01 * static_cast<double>(i);
  const Eigen::VectorXd y = zero_phase_filter(d, x);
  EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Zplp, RejectsBadDesignsAndShortSignals) {
  EXPECT_THROW(design_zplp(200.0, 8.0, 4.0, 60.0), core::InputError);
  EXPECT_THROW(design_zplp(200.0, 4.0, 120.0, 60.0), core::InputError);
  EXPECT_THROW(design_zplp(200.0, 4.0, 8.0, 0.0), core::InputError);
  const ZplpDesign d = design_zplp(200.0, 4.0, 8.0, 60.0);
  EXPECT_THROW(zero_phase_filter(d, Eigen::VectorXd::Zero(500)), core::InputError);
}

// An odd order from Kaiser's formula is raised to the next even one: (50 - 7.95) / (2.285 * 2 pi
// 4 / 200) = 146.4 -> 147 -> 148, so 149 taps, an odd length with a whole-sample delay.
TEST(Zplp, OddKaiserOrderIsRaisedToAnEvenOne) {
  const ZplpDesign d = design_zplp(200.0, 4.0, 8.0, 50.0);
  EXPECT_EQ(d.taps, 149);
  for (Eigen::Index k = 0; k < d.taps; ++k) EXPECT_NEAR(d.h(k), d.h(d.taps - 1 - k), 1e-16);
}

}  // namespace
}  // namespace gyrorig::calib
