#include "gyrorig/calib/calibrate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "calib_synthetic.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

// The paper's two boards on one synthetic swing: an IDG-300-like axis in spec, and an
// IDG-500-like axis inverted at less than half the scale, lagging by 4 ms (its built-in
// low-pass), with a g-sensitive bias shift during the swing.
test::SyntheticSpec two_boards() {
  test::SyntheticSpec s;
  s.gyros.clear();
  test::SyntheticGyro a;
  a.name = "idg300_gyro_y";
  s.gyros.push_back(a);
  test::SyntheticGyro b;
  b.name = "idg500_gyro_y";
  b.kc_V_per_dps = -0.00083;
  b.zb_V = 1.30;
  b.noise_V = 0.8e-3;
  b.delay_s = 0.004;
  b.swing_bias_V = 0.001;
  b.sheet = GyroDatasheet{"IDG-500", 0.002, 10.0, 1.35, 500.0};
  s.gyros.push_back(b);
  return s;
}

bool covers(const Estimate& e, double truth) { return truth >= e.ci95_lo && truth <= e.ci95_hi; }

TEST(Calibrate, RecoversBothBoardsAndThePendulum) {
  const auto spec = two_boards();
  const auto syn = test::make_synthetic(spec, 4);
  const CalibrationResult r = calibrate(syn.input, CalibrationOptions{});
  ASSERT_EQ(r.gyros.size(), 2u);
  EXPECT_NEAR(r.sample_rate_Hz, 200.0, 1e-9);
  // The pendulum: the synthetic swing is exactly the paper's linear model.
  EXPECT_NEAR(r.pendulum.zeta, spec.zeta, 2e-3 * spec.zeta);
  EXPECT_NEAR(r.pendulum.omega_n_rad_s, spec.omega_n_rad_s, 1e-3);
  EXPECT_NEAR(r.pendulum.equilibrium_deg, spec.theta_eq_deg, 0.1);
  EXPECT_LT(r.pendulum.model_rms_error_deg, 0.2);  // pot noise 0.04 deg + static slope error
  EXPECT_NEAR(r.release_angle_deg, -40.0, 0.2);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& g = r.gyros[k];
    const auto& truth = spec.gyros[k];
    SCOPED_TRACE(g.name);
    // Every method within 4 of its own standard errors, and the SEs small (< 0.5 %).
    for (const Estimate* e : {&g.least_squares, &g.total_least_squares, &g.integrated}) {
      EXPECT_NEAR(e->value, truth.kc_V_per_dps, 4.0 * e->std_error);
      EXPECT_LT(e->std_error, 0.005 * std::abs(truth.kc_V_per_dps));
    }
    EXPECT_NEAR(g.zero_bias_V.value, truth.zb_V, 4.0 * g.zero_bias_V.std_error + 1e-6);
    EXPECT_NEAR(g.least_squares_zero_bias_V, truth.zb_V + truth.swing_bias_V, 2e-4);
    EXPECT_NEAR(g.integrated_zero_bias_offset_V, truth.swing_bias_V, 2e-4);
    EXPECT_NEAR(g.delay_s, truth.delay_s, 2e-4);  // a twentieth of a sample... well, of 5 ms
    EXPECT_GT(g.histogram.counts.size(), 10u);
  }
  EXPECT_EQ(core::to_string(r.gyros[0].verdict.verdict), "in_spec");
  EXPECT_EQ(core::to_string(r.gyros[0].verdict.polarity), "normal");
  EXPECT_EQ(core::to_string(r.gyros[1].verdict.verdict), "out_of_spec");
  EXPECT_EQ(core::to_string(r.gyros[1].verdict.polarity), "inverted");
  // The paper's method on the clean board: close, but looser than least squares.
  EXPECT_NEAR(r.gyros[0].histogram_mode.value, 0.0019, 4.0 * r.gyros[0].histogram_mode.std_error);
}

// The verdict is on least squares, and says so: its deviation is least squares' and no other
// method's (their values differ in the last digits at least).
TEST(Calibrate, TheVerdictNamesTheMethodItJudged) {
  const auto syn = test::make_synthetic(test::SyntheticSpec{}, 3);
  const auto r = calibrate(syn.input, CalibrationOptions{});
  const auto& g = r.gyros.at(0);
  EXPECT_EQ(g.histogram_mode.method, ScaleMethod::histogram_mode);
  EXPECT_EQ(g.least_squares.method, ScaleMethod::least_squares);
  EXPECT_EQ(g.total_least_squares.method, ScaleMethod::total_least_squares);
  EXPECT_EQ(g.integrated.method, ScaleMethod::integrated);
  EXPECT_EQ(g.verdict.method, ScaleMethod::least_squares);
  const double nominal = g.datasheet.nominal_scale_V_per_dps;
  EXPECT_EQ(g.verdict.scale_deviation_pct,
            100.0 * (std::abs(g.least_squares.value) / std::abs(nominal) - 1.0));
  for (const Estimate* other : {static_cast<const Estimate*>(&g.histogram_mode),
                                static_cast<const Estimate*>(&g.total_least_squares),
                                static_cast<const Estimate*>(&g.integrated)}) {
    EXPECT_NE(g.verdict.scale_deviation_pct,
              100.0 * (std::abs(other->value) / std::abs(nominal) - 1.0));
  }
}

// A gyro mounted against the pivot's +z: every Kc and interval mirrored, so the chip's own
// (normal) polarity is reported; a sign other than +-1 is refused.
TEST(Calibrate, APivotAxisSignOfMinusOneMirrorsEveryScale) {
  test::SyntheticSpec spec;
  spec.gyros[0].kc_V_per_dps = -0.0019;  // what a reversed chip of +1.9 mV/(deg/s) shows
  auto syn = test::make_synthetic(spec, 2);
  const CalibrationResult as_is = calibrate(syn.input, CalibrationOptions{});
  syn.input.gyros[0].pivot_axis_sign = -1;
  const CalibrationResult r = calibrate(syn.input, CalibrationOptions{});
  const auto& g0 = as_is.gyros[0];
  const auto& g = r.gyros[0];
  for (const auto& [a, b] : {std::pair(&g0.least_squares, &g.least_squares),
                             std::pair(&g0.histogram_mode, &g.histogram_mode),
                             std::pair(&g0.integrated, &g.integrated)}) {
    EXPECT_EQ(b->value, -a->value);
    EXPECT_EQ(b->ci95_lo, -a->ci95_hi);
    EXPECT_EQ(b->ci95_hi, -a->ci95_lo);
    EXPECT_EQ(b->std_error, a->std_error);
  }
  EXPECT_EQ(core::to_string(g0.verdict.polarity), "inverted");
  EXPECT_EQ(core::to_string(g.verdict.polarity), "normal");
  EXPECT_EQ(g.zero_bias_V.value, g0.zero_bias_V.value);
  syn.input.gyros[0].pivot_axis_sign = 0;
  EXPECT_THROW(calibrate(syn.input, CalibrationOptions{}), core::InputError);
}

TEST(Calibrate, TheAnharmonicKcIsAbsentOnAHarmonicSwing) {
  // The synthetic swing is the linear model: its period does not change with amplitude, so
  // the gyro alone cannot give Kc. Reported absent with the reason, not as a number.
  const auto syn = test::make_synthetic(test::SyntheticSpec{}, 2);
  const CalibrationResult r = calibrate(syn.input, CalibrationOptions{});
  const GyroCalibration& g = r.gyros[0];
  EXPECT_FALSE(g.anharmonic_fit.estimated);
  EXPECT_FALSE(g.anharmonic_fit.absent_reason.empty());
  EXPECT_TRUE(std::isnan(g.anharmonic.value));
  EXPECT_EQ(g.anharmonic.method, ScaleMethod::anharmonic);
  EXPECT_GT(g.anharmonic_fit.half_swings, 40);  // the half swings were found
  EXPECT_TRUE(std::isfinite(g.least_squares.value));
}

TEST(Calibrate, FindsTheReleaseWhenNotGiven) {
  auto syn = test::make_synthetic(test::SyntheticSpec{}, 2);
  syn.input.release_t_s.reset();
  const auto r = calibrate(syn.input, CalibrationOptions{});
  EXPECT_TRUE(r.release_estimated);
  EXPECT_NEAR(r.release_t_s, 5.0, 0.01);  // half a period before the first turning point
}

// The bound per gyro: its raw white noise at rest (1 mV, dithering the 12-bit step so the two
// add in quadrature) against the filtered reference rate over the swing the line is fitted to,
// relative to the least-squares Kc. The rest's 980 samples measure the noise to 2.3 % (1 sd).
TEST(Calibrate, TheCramerRaoBoundIsTheRestNoiseOverTheSwingsRateSpread) {
  const auto spec = two_boards();
  const auto syn = test::make_synthetic(spec, 4);
  const CalibrationResult r = calibrate(syn.input, CalibrationOptions{});
  const Eigen::Index n = r.swing_end - r.swing_begin;
  const Eigen::VectorXd w = r.omega_dps.segment(r.swing_begin, n);
  const double s_ww = (w.array() - w.mean()).square().sum();
  for (std::size_t k = 0; k < 2; ++k) {
    const GyroCalibration& g = r.gyros[k];
    const CramerRaoBound& b = g.cramer_rao;
    const double noise = std::hypot(spec.gyros[k].noise_V, spec.lsb_V / std::sqrt(12.0));
    EXPECT_NEAR(b.noise_V, noise, 0.07 * noise) << g.name;
    EXPECT_EQ(b.samples, n);
    EXPECT_NEAR(b.kc_sd_V_per_dps, b.noise_V / std::sqrt(s_ww), 1e-12 * b.kc_sd_V_per_dps);
    EXPECT_DOUBLE_EQ(b.kc_sd_rel, b.kc_sd_V_per_dps / std::abs(g.least_squares.value));
    // No estimator beats it: least squares' own interval (pot and reference noise in it) is wider.
    EXPECT_GT(g.least_squares.std_error, b.kc_sd_V_per_dps) << g.name;
  }
}

TEST(Calibrate, DeterministicForASeed) {
  const auto syn = test::make_synthetic(two_boards(), 5);
  CalibrationOptions o;
  const auto a = calibrate(syn.input, o), b = calibrate(syn.input, o);
  o.seed = 99;
  const auto c = calibrate(syn.input, o);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.gyros[k].least_squares.ci95_lo, b.gyros[k].least_squares.ci95_lo);
    EXPECT_EQ(a.gyros[k].histogram_mode.std_error, b.gyros[k].histogram_mode.std_error);
    EXPECT_EQ(a.gyros[k].least_squares.value, c.gyros[k].least_squares.value);  // no randomness
    EXPECT_NE(a.gyros[k].least_squares.std_error, c.gyros[k].least_squares.std_error);
  }
}

void expect_error(const CalibrationInput& in, const std::string& fragment) {
  try {
    calibrate(in, CalibrationOptions{});
    ADD_FAILURE() << "no error; expected one with '" << fragment << "'";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Calibrate, BadInputsSayWhatIsWrong) {
  const auto good = test::make_synthetic(test::SyntheticSpec{}, 1).input;
  auto in = good;
  in.rest_periods.clear();
  expect_error(in, "no rest period");
  in = good;
  in.rest_periods = {{3.0, 8.0, ""}};  // includes the release
  expect_error(in, "moves during the rest period");
  in = good;
  in.rest_periods = {{100.0, 101.0, ""}};
  expect_error(in, "holds 0 samples");
  in = good;
  in.gyros[0].V.setConstant(1.5);
  expect_error(in, "is constant over the whole recording");
  in = good;
  in.pot_V.setConstant(1.2);
  expect_error(in, "pot signal is constant");
  in = good;
  in.t_s(500) = in.t_s(499);
  expect_error(in, "time does not increase at sample 500");
  in = good;
  in.t_s.tail(6000).array() += 0.5;  // a gap
  expect_error(in, "a gap or jitter");
  in = good;
  in.gyros[0].V(700) = std::nan("");
  expect_error(in, "sample 700 is not a number");
  in = good;
  in.pot_static.reset();
  expect_error(in, "no potentiometer calibration");
  // A swing of 3 degrees: 3 * 4.4 = 13 deg/s peak, below the 20 deg/s threshold.
  test::SyntheticSpec small;
  small.theta0_deg = -3.0 + small.theta_eq_deg;
  expect_error(test::make_synthetic(small, 1).input, "swing too small");
}

// Monte Carlo over seeds: the motion is fixed, the noise and the static table change.
struct MethodStats {
  std::string name;
  double truth = 0;
  double sum_err = 0, sum_err2 = 0, sum_se = 0;
  int covered = 0, n = 0;
  void add(const Estimate& e) {
    const double err = (e.value - truth) / std::abs(truth);
    sum_err += err;
    sum_err2 += err * err;
    sum_se += e.std_error / std::abs(truth);
    covered += covers(e, truth);
    ++n;
  }
  double mean() const { return sum_err / n; }
  double sd() const { return std::sqrt(std::max(0.0, sum_err2 / n - mean() * mean())); }
  double coverage() const { return static_cast<double>(covered) / n; }
  double se_over_sd() const { return sum_se / n / sd(); }
};

struct MonteCarlo {
  MethodStats mode{"histogram_mode"}, ls{"least_squares"}, tls{"total_least_squares"},
      integ{"integrated"}, zb{"zero_bias"};
};

MonteCarlo run_monte_carlo(const std::string& title, const test::SyntheticSpec& spec, int seeds,
                           CalibrationOptions opt = {}) {
  MonteCarlo mc;
  for (auto* m : {&mc.mode, &mc.ls, &mc.tls, &mc.integ}) m->truth = spec.gyros[0].kc_V_per_dps;
  mc.zb.truth = spec.gyros[0].zb_V;
  for (int s = 1; s <= seeds; ++s) {
    opt.seed = static_cast<std::uint64_t>(1000 + s);
    const auto r = calibrate(test::make_synthetic(spec, static_cast<std::uint64_t>(s)).input, opt);
    const auto& g = r.gyros[0];
    mc.mode.add(g.histogram_mode);
    mc.ls.add(g.least_squares);
    mc.tls.add(g.total_least_squares);
    mc.integ.add(g.integrated);
    mc.zb.add(g.zero_bias_V);
  }
  std::printf("\n%s (%d seeds): error relative to truth, %%\n", title.c_str(), seeds);
  std::printf("  %-20s %10s %10s %10s %9s\n", "method", "mean", "sd", "mean SE", "coverage");
  for (const auto* m : {&mc.mode, &mc.ls, &mc.tls, &mc.integ, &mc.zb}) {
    std::printf("  %-20s %+10.4f %10.4f %10.4f %9.3f\n", m->name.c_str(), 100 * m->mean(),
                100 * m->sd(), 100 * m->sum_se / m->n, m->coverage());
  }
  return mc;
}

// 200 seeds: a correct 95 % interval then covers 95 +- 1.5 %, so [90, 99] fails only for a
// real fault, not by chance (for 50 seeds the binomial spread alone is +- 3 %).
constexpr int kSeeds = 200;

// Coverage alone passes an interval 20 % too wide (it then covers 98.5 %), so the mean SE
// must also match the seeds' spread: the sd of 200 values is itself uncertain by
// 1 / sqrt(2 * 199) = 5 %, and 15 % is three of that.
void expect_covers(const MethodStats& m) {
  EXPECT_GE(m.coverage(), 0.90) << m.name;
  EXPECT_LE(m.coverage(), 0.99) << m.name;
  EXPECT_NEAR(m.se_over_sd(), 1.0, 0.15) << m.name;
}

// The synthetic gyro has no bend, so the line's slope is its scale too: the tests of the line's
// own statistics (its dilution, the paper's coarse mode) ask for it by name.
CalibrationOptions line_slope() {
  CalibrationOptions o;
  o.zero_rate_scale = false;
  return o;
}

TEST(CalibrateMonteCarlo, EveryMethodIsUnbiasedAndCoversOnTheRealisticRig) {
  const MonteCarlo mc = run_monte_carlo("realistic rig, the line's slope", test::SyntheticSpec{},
                                        kSeeds, line_slope());
  for (const auto* m : {&mc.mode, &mc.ls, &mc.tls, &mc.integ, &mc.zb}) {
    expect_covers(*m);
    // Unbiased: the mean error within 3 standard errors of the mean.
    EXPECT_LT(std::abs(m->mean()), 3.0 * m->sd() / std::sqrt(kSeeds)) << m->name;
  }
  // The paper's method is the coarsest.
  EXPECT_GT(mc.mode.sd(), mc.ls.sd());
}

TEST(CalibrateMonteCarlo, TheDefaultZeroRateScaleCoversOnTheRealisticRig) {
  // The default, every Kc at zero rate: the cubic fitted on a gyro that has none.
  ASSERT_TRUE(CalibrationOptions{}.zero_rate_scale);
  const MonteCarlo mc =
      run_monte_carlo("realistic rig, at zero rate", test::SyntheticSpec{}, kSeeds);
  for (const auto* m : {&mc.ls, &mc.tls, &mc.integ, &mc.zb}) {
    expect_covers(*m);
    EXPECT_LT(std::abs(m->mean()), 3.0 * m->sd() / std::sqrt(kSeeds)) << m->name;
  }
  // Not yet honest, and held where it is (docs/calibrate.md, "The default: the scale at zero
  // rate"): the histogram's share of the cubic, se(c) times its bin's mean omega^2, makes its
  // interval 1.22 times its spread; wider than 1.35 or narrower than 1.0 is a change.
  EXPECT_GE(mc.mode.coverage(), 0.95);
  EXPECT_GT(mc.mode.se_over_sd(), 1.0);
  EXPECT_LT(mc.mode.se_over_sd(), 1.35);
  EXPECT_LT(std::abs(mc.mode.mean()), 3.0 * mc.mode.sd() / std::sqrt(kSeeds));
}

TEST(CalibrateMonteCarlo, SwingOnlyErrorsShowTheHistogramModeIsCoarser) {
  // An exactly known pot slope leaves only the swing's own noise: the histogram mode scatters
  // several times more than least squares, which uses every sample weighted by omega^2.
  test::SyntheticSpec spec;
  spec.static_trial_noise_V = 1e-6;
  const MonteCarlo mc =
      run_monte_carlo("swing noise only (exact pot slope), the line", spec, kSeeds, line_slope());
  for (const auto* m : {&mc.ls, &mc.tls, &mc.integ}) expect_covers(*m);
  EXPECT_GT(mc.mode.sd(), 3.0 * mc.ls.sd());
}

TEST(CalibrateMonteCarlo, TheZeroRateScaleCoversWithSwingNoiseOnly) {
  // The scale at zero rate (b of V = a + b omega + c omega^3) against an exact pot slope: the
  // cubic is fitted on a gyro that has none, so b scatters more than the line's slope (omega
  // and omega^3 are 0.9 correlated over a swing), and its interval must say by how much.
  test::SyntheticSpec spec;
  spec.static_trial_noise_V = 1e-6;
  CalibrationOptions opt;
  opt.zero_rate_scale = true;
  const MonteCarlo mc = run_monte_carlo("zero-rate scale, swing noise only", spec, kSeeds, opt);
  for (const auto* m : {&mc.ls, &mc.tls, &mc.integ}) {
    expect_covers(*m);
    EXPECT_LT(std::abs(m->mean()), 3.0 * m->sd() / std::sqrt(kSeeds)) << m->name;
  }
}

TEST(CalibrateMonteCarlo, TheZeroRateScaleCoversABentGyroWithSwingNoiseOnly) {
  // A gyro with a cubic (0.3 % at the swing's 176 deg/s peak) against an exact pot slope: a
  // resampled run of large early half swings draws a steeper line than one of small late ones.
  // Least squares resamples the residual, which does not see that; Deming's pairs and the
  // integrated form's half swings did, until each replicate's own bend was taken out (their
  // intervals were 4 and 5.7 times the error against an exact reference on the paper's rig).
  test::SyntheticSpec spec;
  spec.static_trial_noise_V = 1e-6;
  spec.gyros[0].cubic_V_per_dps3 = 1.9e-10;
  const MonteCarlo mc =
      run_monte_carlo("zero-rate scale of a bent gyro, swing noise only", spec, kSeeds);
  for (const auto* m : {&mc.ls, &mc.tls, &mc.integ}) {
    expect_covers(*m);
    EXPECT_LT(std::abs(m->mean()), 3.0 * m->sd() / std::sqrt(kSeeds)) << m->name;
  }
}

TEST(CalibrateMonteCarlo, TheZeroRateScaleCoversAWanderingBias) {
  // A bias that walks (a rate random walk of 60 uV/rt(s), with 0.3 mV of white noise) against
  // an exact pot slope. Over the swing the walk moves Kc only through its part at the swing's
  // frequency, but its level differs by a few hundred microvolts from one end of the swing to
  // the other. The bootstrap lays residual runs drawn anywhere over the swing's own runs: over
  // an odd number of half swings omega sums to a half swing's, and the level each run brought
  // along scattered the replicates as the walk never scatters the estimate (least squares' and
  // Deming's mean SE was 1.57 times their spread over these seeds, covering 0.995). Runs of
  // whole periods sum omega to about nothing: 1.06 and 1.08.
  test::SyntheticSpec spec;
  spec.static_trial_noise_V = 1e-6;
  spec.gyros[0].noise_V = 0.3e-3;
  spec.gyros[0].bias_walk_V_per_rts = 60e-6;
  const MonteCarlo mc = run_monte_carlo("zero-rate scale, a wandering bias", spec, kSeeds);
  for (const auto* m : {&mc.ls, &mc.tls}) {
    expect_covers(*m);
    EXPECT_LT(std::abs(m->mean()), 3.0 * m->sd() / std::sqrt(kSeeds)) << m->name;
  }
}

TEST(CalibrateMonteCarlo, TheHistogramModeCoversABiasThatDiffersDuringTheSwing) {
  // The swing's bias 150 uV below the rest's on every seed (the IDG-300 rig's least-squares
  // intercept sits 75 uV below its rest ZB: over 400 seeds with the wander off, sd 14 uV, the
  // rest ZB's own standard error), with the rig's 0.42 mV of white noise, against an exact
  // pot slope. Every Kc(t) the replicates recount already holds that departure; drawn again as
  // one ZB offset of the swing's RMS bias distance from ZB, it moved the + and - half swings'
  // Kc(t) apart and the grouped mode by its local slope, which the seeds do not show: the
  // mode's mean SE was 1.64 times its spread over these seeds (coverage 1.000); with ZB's own
  // standard error drawn, 1.04 (0.960).
  test::SyntheticSpec spec;
  spec.static_trial_noise_V = 1e-6;
  spec.gyros[0].swing_bias_V = -150e-6;
  spec.gyros[0].noise_V = 0.42e-3;
  const MonteCarlo mc =
      run_monte_carlo("zero-rate scale, bias 150 uV lower while swinging", spec, kSeeds);
  expect_covers(mc.mode);
  EXPECT_LT(std::abs(mc.mode.mean()), 3.0 * mc.mode.sd() / std::sqrt(kSeeds));
}

TEST(SwingBeyondTable, SaysWhenTheSwingLeavesTheStaticTablesAngles) {
  CalibrationResult r;
  r.pot.from_table = true;
  r.pot.angle_min_deg = -40.0;
  r.pot.angle_max_deg = 40.0;
  // The rest before the swing sits at -60 deg: only the swing's samples count.
  r.angle_deg = (Eigen::VectorXd(6) << -60.0, -40.6, 39.2, -30.0, 20.0, 0.0).finished();
  r.swing_begin = 1;
  r.swing_end = 6;
  EXPECT_FALSE(swing_beyond_table(r).has_value());  // within the 1 deg tolerance
  r.angle_deg(1) = -50.9;
  const auto b = swing_beyond_table(r);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->swing_min_deg, -50.9);
  EXPECT_EQ(b->swing_max_deg, 39.2);
  EXPECT_EQ(b->table_min_deg, -40.0);
  EXPECT_EQ(b->table_max_deg, 40.0);
  EXPECT_FALSE(swing_beyond_table(r, 11.0).has_value());
  r.angle_deg(1) = -40.0;
  r.angle_deg(2) = 41.5;  // beyond the top end too
  EXPECT_TRUE(swing_beyond_table(r).has_value());
  r.pot.from_table = false;  // a slope given, not fitted to a table: nothing to leave
  EXPECT_FALSE(swing_beyond_table(r).has_value());
}

TEST(CalibrateMonteCarlo, GSensitiveBiasShiftBiasesTheHistogramModeOnly) {
  // A bias 3 mV higher while swinging than at rest (g-sensitivity): Kc(t) = Kc + e / omega(t)
  // splits the distribution, and the mode moves; least squares fits its own intercept and the
  // integrated form absorbs the shift, so they stay unbiased and keep their coverage.
  test::SyntheticSpec spec;
  spec.static_trial_noise_V = 1e-6;
  spec.gyros[0].swing_bias_V = 0.003;
  const MonteCarlo mc = run_monte_carlo("bias shift of 3 mV during the swing", spec, kSeeds);
  for (const auto* m : {&mc.ls, &mc.tls, &mc.integ}) expect_covers(*m);
  EXPECT_GT(std::abs(mc.mode.mean()), 10.0 * mc.ls.sd());
  EXPECT_GT(mc.mode.sd(), 20.0 * mc.ls.sd());
}

TEST(CalibrateMonteCarlo, NoisyReferenceAttenuatesLeastSquaresNotDeming) {
  // Pot noise 12 times larger: the reference rate is noisy, ordinary least squares is
  // attenuated by var(noise) / var(omega) (regression dilution) and its interval misses;
  // Deming with the noise ratio measured at rest is not.
  test::SyntheticSpec spec;
  spec.static_trial_noise_V = 1e-6;
  spec.pot_noise_V = 5e-3;
  const MonteCarlo mc =
      run_monte_carlo("noisy reference (pot noise 5 mV), the line", spec, kSeeds, line_slope());
  EXPECT_LT(mc.ls.mean(), -3.0 * mc.ls.sd());
  EXPECT_LT(mc.ls.coverage(), 0.9);
  EXPECT_LT(std::abs(mc.tls.mean()), 3.0 * mc.tls.sd() / std::sqrt(kSeeds));
  // Deming's SE matches the seeds' spread (within the 15 % that 200 seeds resolve): with the
  // swing's blocks cut anywhere, the noisy pot's telescoping derivative noise made it 1.27
  // times the spread (coverage 0.99); blocks of whole half swings give 1.00.
  expect_covers(mc.tls);
  expect_covers(mc.integ);
}

}  // namespace
}  // namespace gyrorig::calib
