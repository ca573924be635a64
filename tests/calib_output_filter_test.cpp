#include "gyrorig/calib/output_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "calib_synthetic.hpp"
#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPeriod_s = 1.3136;  // the IDG-500 scene's damped period
constexpr double kF0_Hz = 1.0 / kPeriod_s;

// The delay a filter of this phase shows at the swing's frequency.
double delay_for_phase(double phase_rad) { return phase_rad / (2.0 * kPi * kF0_Hz); }

TEST(OutputFilter, AFirstOrderFilterGivesItsCornerAndTheGainAtTheHighEnd) {
  const double x = kF0_Hz / 10.0;  // a single pole at 10 Hz
  const OutputFilter f = estimate_output_filter(delay_for_phase(std::atan(x)), kPeriod_s);
  EXPECT_EQ(f.filtered_channel, "gyro");
  EXPECT_NEAR(f.corner_Hz_first_order, 10.0, 1e-9);
  // 1 / |H| = sqrt(1 + x^2) is the top of the range [1, 1 / cos(phase)]: the correction is
  // its middle and the uniform's half-width sqrt(3) sigma reaches it.
  const double dc = std::sqrt(1.0 + x * x);
  EXPECT_NEAR(f.gain_correction, 0.5 * (1.0 + dc), 1e-12);
  EXPECT_NEAR(f.gain_correction * (1.0 + std::sqrt(3.0) * f.gain_correction_rel_std), dc, 1e-12);
}

TEST(OutputFilter, ASecondOrderButterworthGivesItsCornerAndLiesInsideTheRange) {
  const double x = kF0_Hz / 10.0;
  const double phase = std::atan2(std::sqrt(2.0) * x, 1.0 - x * x);
  const OutputFilter f = estimate_output_filter(delay_for_phase(phase), kPeriod_s);
  EXPECT_NEAR(f.corner_Hz_second_order, 10.0, 1e-9);
  const double dc = std::sqrt(1.0 + x * x * x * x);  // 1 / |H| of the Butterworth
  const double half = std::sqrt(3.0) * f.gain_correction_rel_std * f.gain_correction;
  EXPECT_GE(dc, f.gain_correction - half - 1e-15);
  EXPECT_LE(dc, f.gain_correction + half);
  EXPECT_NEAR(dc, 1.0, 2e-5);  // flat to the fourth power: the low end of the range
}

TEST(OutputFilter, AReferenceThatLagsScalesKcDown) {
  const OutputFilter f = estimate_output_filter(-delay_for_phase(0.1), kPeriod_s);
  EXPECT_EQ(f.filtered_channel, "reference");
  EXPECT_NEAR(f.phase_deg, -0.1 * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(f.gain_correction, 0.5 * (1.0 + std::cos(0.1)), 1e-12);
  EXPECT_NEAR(f.corner_Hz_first_order, kF0_Hz / std::tan(0.1), 1e-9);
}

TEST(OutputFilter, NoDelayNoCorrection) {
  const OutputFilter f = estimate_output_filter(0.0, kPeriod_s);
  EXPECT_EQ(f.filtered_channel, "none");
  EXPECT_EQ(f.gain_correction, 1.0);
  EXPECT_EQ(f.gain_correction_rel_std, 0.0);
  EXPECT_EQ(f.corner_Hz_first_order, 0.0);
}

TEST(OutputFilter, APhaseOf60DegreesOrABadPeriodIsRefused) {
  EXPECT_THROW(estimate_output_filter(delay_for_phase(kPi / 3.0), kPeriod_s), core::InputError);
  EXPECT_NO_THROW(estimate_output_filter(delay_for_phase(0.99 * kPi / 3.0), kPeriod_s));
  EXPECT_THROW(estimate_output_filter(0.01, 0.0), core::InputError);
  EXPECT_THROW(estimate_output_filter(std::nan(""), kPeriod_s), core::InputError);
}

TEST(OutputFilter, ItsCorrectionIsTheUniformRange) {
  const OutputFilter f = estimate_output_filter(delay_for_phase(0.08), kPeriod_s);
  const ScaleCorrection c = dc_correction(f);
  EXPECT_EQ(c.factor, f.gain_correction);
  EXPECT_EQ(c.rel_std, f.gain_correction_rel_std);
  EXPECT_EQ(c.min, 1.0);
  EXPECT_NEAR(c.max, 1.0 / std::cos(0.08), 1e-15);
  EXPECT_NE(c.what.find("output filter"), std::string::npos);
}

// The defect found from outside: an exactly known pot slope (the interval is then the
// swing's noise alone, about +-0.02 %) and a gyro behind a first-order filter at 10 Hz, whose
// gain at the swing is 0.25 % low: the top of the correction's range, the hardest filter to
// cover. Over 100 seeds, the corrected least squares, Deming and integrated Kc cover the DC
// scale in at least 90 % of seeds (an honest 95 % interval falls under 90 of 100 in 1.7 % of
// such runs); without the correction they cover it in under a tenth (their error is ten of
// their standard errors).
TEST(OutputFilterMonteCarlo, AFilteredGyroIsCorrectedToDcAndItsIntervalsCover) {
  test::SyntheticSpec spec;
  spec.static_trial_noise_V = 1e-6;
  spec.gyros[0].lpf_tau_s = 1.0 / (2.0 * kPi * 10.0);
  const double truth = spec.gyros[0].kc_V_per_dps;
  const int seeds = 100;
  int covered[3] = {0, 0, 0}, covered_uncorrected = 0;
  double corner_sum = 0.0, err_pct[3] = {0, 0, 0}, se_pct[3] = {0, 0, 0};
  for (int s = 1; s <= seeds; ++s) {
    CalibrationOptions opt;
    opt.seed = static_cast<std::uint64_t>(5000 + s);
    const auto r = calibrate(test::make_synthetic(spec, static_cast<std::uint64_t>(s)).input, opt);
    const GyroCalibration& g = r.gyros[0];
    int k = 0;
    for (const Estimate* e : {&g.least_squares, &g.total_least_squares, &g.integrated}) {
      covered[k] += e->ci95_lo <= truth && truth <= e->ci95_hi;
      err_pct[k] += 100.0 * (e->value - truth) / truth / seeds;
      se_pct[k++] += 100.0 * e->std_error / truth / seeds;
    }
    const double c = g.output_filter.gain_correction * g.nonlinearity.correction.factor;
    covered_uncorrected += g.least_squares.ci95_lo / c <= truth &&
                           truth <= g.least_squares.ci95_hi / c;  // generous: the wide interval
    corner_sum += g.output_filter.corner_Hz_first_order;
  }
  std::printf("coverage of the DC scale: LS %d, TLS %d, integrated %d of %d; LS uncorrected %d\n",
              covered[0], covered[1], covered[2], seeds, covered_uncorrected);
  std::printf("mean error %% (mean SE %%): LS %+.4f (%.4f), TLS %+.4f (%.4f), int %+.4f (%.4f)\n",
              err_pct[0], se_pct[0], err_pct[1], se_pct[1], err_pct[2], se_pct[2]);
  for (int k = 0; k < 3; ++k) EXPECT_GE(covered[k], 90) << k;
  EXPECT_LT(covered_uncorrected, 10);
  // The delay holds the corner: a single pole's, read back within 2 % (the delay's
  // cross-correlation is good to about 0.1 ms of its 15.9 ms).
  EXPECT_NEAR(corner_sum / seeds, 10.0, 0.2);
}

}  // namespace
}  // namespace gyrorig::calib
