// The GUM budget of the least-squares Kc: each line against its closed form, the combination
// (root sum of squares, Welch-Satterthwaite, Student's t), and each Type A line against the
// spread it predicts, one source switched on at a time (JCGM 101's check by simulation).
#include "gyrorig/calib/uncertainty_budget.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "calib_synthetic.hpp"
#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/calib/stats.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

BudgetInput example_input() {
  BudgetInput in;
  in.kc_V_per_dps = -0.002;  // a reversed mounting: every contribution uses |Kc|
  in.s_omega_dps2 = 4.0e7;
  in.s_alpha_dps2_per_s2 = 9.0e8;
  in.swing_frequency_Hz = 0.75;
  in.sample_rate_Hz = 200.0;
  in.gyro_rest_variance_V2 = 1.0e-6;
  in.gyro_lsb_V = 1.0e-3;
  in.gyro_rest_dof = 900.0;
  in.angle_rest_variance_deg2 = 4.0e-4;
  in.angle_lsb_deg = 0.03;
  in.angle_rest_dof = 900.0;
  in.swing_bootstrap_rel_variance = 5.0e-9;  // below the white lines' 6.4e-9
  in.swing_bootstrap_dof = 30.0;
  in.reference_scale_rel_std = 2.0e-3;
  in.reference_scale_dof = 41.0;
  in.clock_tolerance_ppm = 50.0;
  in.bend_shift_pct = 0.1;
  return in;
}

const BudgetLine& line_of(const UncertaintyBudget& b, const std::string& source) {
  for (const auto& l : b.lines) {
    if (l.source == source) return l;
  }
  throw std::runtime_error("no budget line " + source);
}

TEST(UncertaintyBudget, EachLineIsItsClosedForm) {
  const BudgetInput in = example_input();
  const UncertaintyBudget b = uncertainty_budget(in);
  const double kc = 0.002;
  const double sg = std::sqrt(1.0e-6 - 1.0e-6 / 12.0), sa = std::sqrt(4.0e-4 - 9.0e-4 / 12.0);
  EXPECT_NEAR(line_of(b, "gyro_noise").contribution_V_per_dps, sg / std::sqrt(4.0e7), 1e-18);
  EXPECT_NEAR(line_of(b, "reference_noise").contribution_V_per_dps,
              kc * sa * std::sqrt(9.0e8) / 4.0e7, 1e-18);
  EXPECT_NEAR(line_of(b, "gyro_quantisation").contribution_V_per_dps,
              1.0e-3 / std::sqrt(12.0) / std::sqrt(4.0e7), 1e-18);
  EXPECT_NEAR(line_of(b, "reference_quantisation").contribution_V_per_dps,
              kc * 0.03 / std::sqrt(12.0) * std::sqrt(9.0e8) / 4.0e7, 1e-18);
  EXPECT_NEAR(line_of(b, "reference_scale").contribution_V_per_dps, kc * 2.0e-3, 1e-18);
  EXPECT_NEAR(line_of(b, "clock").contribution_V_per_dps, kc * 50e-6 / std::sqrt(3.0), 1e-18);
  const double w = 2.0 * std::numbers::pi * 0.75, ud = 0.05 / (200.0 * std::sqrt(3.0));
  EXPECT_NEAR(line_of(b, "delay").contribution_V_per_dps, kc * w * w * ud * ud / 2.0, 1e-20);
  // The bootstrap saw less than the white lines add up to: nothing wanders.
  EXPECT_EQ(line_of(b, "gyro_noise_wander").contribution_V_per_dps, 0.0);
  // A pot's reference: no eccentricity; the bend not applied says by how much it bends.
  EXPECT_EQ(line_of(b, "eccentricity").distribution, "none");
  EXPECT_EQ(line_of(b, "bend").contribution_V_per_dps, 0.0);
  EXPECT_NE(line_of(b, "bend").note.find("0.1000 %"), std::string::npos);
  EXPECT_EQ(line_of(b, "level").contribution_V_per_dps, 0.0);
  EXPECT_EQ(b.dominant, "reference_scale");
}

TEST(UncertaintyBudget, CombinesByRootSumOfSquaresWithWelchSatterthwaite) {
  const UncertaintyBudget b = uncertainty_budget(example_input());
  double var = 0.0, ws = 0.0;
  for (const auto& l : b.lines) {
    var += l.contribution_V_per_dps * l.contribution_V_per_dps;
    if (std::isfinite(l.dof)) ws += std::pow(l.contribution_V_per_dps, 4) / l.dof;
  }
  EXPECT_DOUBLE_EQ(b.combined_V_per_dps, std::sqrt(var));
  EXPECT_DOUBLE_EQ(b.dof_effective, var * var / ws);
  EXPECT_DOUBLE_EQ(b.coverage_factor, student_t95(b.dof_effective));
  EXPECT_DOUBLE_EQ(b.expanded_V_per_dps, b.coverage_factor * b.combined_V_per_dps);
  // The reference scale (41 dof) dominates: nu_eff a little above its 41.
  EXPECT_GT(b.dof_effective, 41.0);
  EXPECT_LT(b.dof_effective, 60.0);
}

TEST(UncertaintyBudget, AnEncoderIsExactAndItsEccentricityArcsine) {
  BudgetInput in = example_input();
  in.reference_is_encoder = true;
  in.eccentricity_arcsec = 20.0;
  in.bend_applied = true;
  in.bend.rel_std = 1e-4;
  in.swing_bootstrap_rel_variance = 4.0e-8;
  const UncertaintyBudget b = uncertainty_budget(in);
  EXPECT_EQ(line_of(b, "reference_scale").contribution_V_per_dps, 0.0);
  const double a_rad = 20.0 / 3600.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(line_of(b, "eccentricity").contribution_V_per_dps, 0.002 * a_rad / std::sqrt(2.0),
              1e-18);
  EXPECT_NEAR(line_of(b, "bend").contribution_V_per_dps, 0.002 * 1e-4, 1e-18);
  // The bootstrap's 2e-4 relative sd exceeds the white lines: the excess is the wander line.
  double white2 = 0.0;
  for (const char* s :
       {"gyro_noise", "reference_noise", "gyro_quantisation", "reference_quantisation"}) {
    white2 += std::pow(line_of(b, s).contribution_V_per_dps / 0.002, 2);
  }
  EXPECT_NEAR(line_of(b, "gyro_noise_wander").contribution_V_per_dps,
              0.002 * std::sqrt(4.0e-8 - white2), 1e-15);
  in.eccentricity_arcsec.reset();
  const UncertaintyBudget unstated = uncertainty_budget(in);
  EXPECT_NE(line_of(unstated, "eccentricity").note.find("not stated"), std::string::npos);
}

TEST(UncertaintyBudget, RefusesWhatItCannotCombine) {
  BudgetInput in = example_input();
  in.kc_V_per_dps = 0.0;
  EXPECT_THROW(uncertainty_budget(in), core::InputError);
  in = example_input();
  in.s_omega_dps2 = 0.0;
  EXPECT_THROW(uncertainty_budget(in), core::InputError);
  in = example_input();
  in.clock_tolerance_ppm = -1.0;
  EXPECT_THROW(uncertainty_budget(in), core::InputError);
  in = example_input();
  in.gyro_rest_variance_V2 = std::nan("");
  EXPECT_THROW(uncertainty_budget(in), core::InputError);
}

// With the bend applied the white lines are b's of V = a + b omega + c omega^3, computed here
// independently: b's row h of (X'X)^-1 X' by QR gives the gyro's sensitivity as its norm, and
// the reference's (V moves by -Kc delta, delta = eta', moved onto eta by parts as the line's
// line is) as Kc times the norm of h's own derivative. By parts leaves out the window's two
// ends, for the line as for the cubic; the Monte Carlo tests below see them. The bend line
// keeps only what is left of its draw once the white noise's share through c is taken out.
TEST(UncertaintyBudget, AtZeroRateTheWhiteLinesAreTheCubicFitsOwn) {
  const double fs = 200.0, kc = 0.002;
  const Eigen::Index n = 3000;
  Eigen::VectorXd om(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    om(i) = 150.0 * std::exp(-0.05 * t) * std::sin(2.0 * std::numbers::pi * 0.76 * t);
  }
  const SwingMoments m = swing_moments(om, fs);
  BudgetInput in = example_input();
  in.s_omega_dps2 = m.s_omega_dps2;
  in.s_alpha_dps2_per_s2 = m.s_alpha_dps2_per_s2;
  in.beta_dps2 = m.beta_dps2;
  in.s_cubic_resid_dps6 = m.s_cubic_resid_dps6;
  in.s_cubic_rate_dps6_per_s2 = m.s_cubic_rate_dps6_per_s2;
  in.s_alpha_cubic_rate_dps4_per_s2 = m.s_alpha_cubic_rate_dps4_per_s2;
  in.bend_applied = true;
  in.bend.rel_std = 1e-3;
  Eigen::MatrixXd X(n, 3);
  X.col(0).setOnes();
  X.col(1) = om;
  X.col(2) = om.array().cube().matrix();
  const Eigen::MatrixXd H = X.colPivHouseholderQr().solve(Eigen::MatrixXd::Identity(n, n));
  const Eigen::VectorXd hb = H.row(1).transpose();
  Eigen::VectorXd through_diff(n);  // h's central difference, one-sided at the ends
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index lo = i == 0 ? 0 : i - 1, hi = i == n - 1 ? n - 1 : i + 1;
    through_diff(i) = (hb(hi) - hb(lo)) * fs / static_cast<double>(hi - lo);
  }
  const UncertaintyBudget b = uncertainty_budget(in);
  const double sg = std::sqrt(1.0e-6 - 1.0e-6 / 12.0), sa = std::sqrt(4.0e-4 - 9.0e-4 / 12.0);
  EXPECT_NEAR(line_of(b, "gyro_noise").contribution_V_per_dps / (sg * hb.norm()), 1.0, 1e-9);
  EXPECT_NEAR(
      line_of(b, "reference_noise").contribution_V_per_dps / (kc * sa * through_diff.norm()), 1.0,
      1e-9);
  // About twice the line's: omega and omega^3 are 0.9 correlated over a swing.
  EXPECT_GT(hb.norm() * std::sqrt(m.s_omega_dps2), 1.8);
  const double via =
      (1.0e-6 * (hb.squaredNorm() - 1.0 / m.s_omega_dps2) +
       4.0e-4 * kc * kc *
           (through_diff.squaredNorm() - m.s_alpha_dps2_per_s2 / std::pow(m.s_omega_dps2, 2))) /
      (kc * kc);
  EXPECT_NEAR(line_of(b, "bend").contribution_V_per_dps / kc, std::sqrt(1e-6 - via), 1e-9);
}

TEST(UncertaintyBudget, SwingMomentsOfASine) {
  // omega = A sin(w t) over whole periods: S_ww = n A^2 / 2; the central difference's alpha
  // is A w cos(w t) times sin(w h) / (w h), so S_aa = n (A w)^2 / 2 times that squared.
  const double fs = 200.0, A = 100.0, w = 2.0 * std::numbers::pi * 0.5;
  const Eigen::Index n = 4000;  // ten periods
  Eigen::VectorXd om(n);
  for (Eigen::Index i = 0; i < n; ++i) om(i) = A * std::sin(w * static_cast<double>(i) / fs);
  const SwingMoments m = swing_moments(om, fs);
  EXPECT_NEAR(m.s_omega_dps2 / (n * A * A / 2.0), 1.0, 1e-9);
  const double gain = std::sin(w / fs) / (w / fs);
  // The two one-sided ends differ from the centre stencil: a part in n of the sum.
  EXPECT_NEAR(m.s_alpha_dps2_per_s2 / (n * A * A * w * w / 2.0 * gain * gain), 1.0, 2e-3);
}

// One source at a time on a synthetic swing (no ADC, so its steps add nothing): the spread
// of the least-squares Kc over seeds against the budget line of that source, averaged over the
// seeds. 100 seeds: a standard deviation is known to 1 / sqrt(2 * 99) = 7 %, so 20 % is three
// of that.
struct OneSource {
  double spread_rel = 0.0, line_rel = 0.0, combined_rel = 0.0;
};

OneSource one_source(const test::SyntheticSpec& spec, const std::string& source, int seeds,
                     bool zero_rate = true) {
  CalibrationOptions opt;
  opt.zero_rate_scale = zero_rate;
  opt.clock_tolerance_ppm = 0.0;  // the synthetic clock is exact
  opt.bootstrap_replicates = 200;
  const double truth = spec.gyros[0].kc_V_per_dps;
  double s1 = 0.0, s2 = 0.0, line = 0.0, combined = 0.0;
  for (int s = 1; s <= seeds; ++s) {
    opt.seed = static_cast<std::uint64_t>(s);
    const auto r = calibrate(test::make_synthetic(spec, static_cast<std::uint64_t>(s)).input, opt);
    const auto& g = r.gyros[0];
    const double e = g.least_squares.value / truth - 1.0;
    s1 += e;
    s2 += e * e;
    line += line_of(g.uncertainty_budget, source).contribution_V_per_dps / std::abs(truth);
    combined += g.uncertainty_budget.combined_V_per_dps / std::abs(truth);
  }
  const double n = seeds;
  OneSource o;
  o.spread_rel = std::sqrt((s2 - s1 * s1 / n) / (n - 1.0));
  o.line_rel = line / n;
  o.combined_rel = combined / n;
  std::printf("  %-16s %-9s spread %.5f %%  line %.5f %%  combined %.5f %%\n", source.c_str(),
              zero_rate ? "zero rate" : "the line", 100 * o.spread_rel, 100 * o.line_rel,
              100 * o.combined_rel);
  return o;
}

test::SyntheticSpec quiet_spec() {
  test::SyntheticSpec spec;
  spec.lsb_V = 0.0;
  spec.pot_noise_V = 1e-9;
  spec.static_trial_noise_V = 1e-9;
  spec.gyros[0].noise_V = 1e-9;
  return spec;
}

constexpr int kSeeds = 100;

// At zero rate (the default) the white noise reaches Kc through the line and the cubic, about
// twice the line's share: both must be the line's, and the bend line only what is left.
TEST(UncertaintyBudgetMonteCarlo, GyroNoiseLineIsTheSpreadItCauses) {
  test::SyntheticSpec spec = quiet_spec();
  spec.gyros[0].noise_V = 2e-3;
  for (const bool zero_rate : {true, false}) {
    const OneSource o = one_source(spec, "gyro_noise", kSeeds, zero_rate);
    EXPECT_NEAR(o.line_rel / o.spread_rel, 1.0, 0.2) << zero_rate;
    EXPECT_NEAR(o.combined_rel / o.spread_rel, 1.0, 0.2) << zero_rate;
  }
}

TEST(UncertaintyBudgetMonteCarlo, ReferenceNoiseLineIsTheSpreadItCauses) {
  test::SyntheticSpec spec = quiet_spec();
  spec.pot_noise_V = 2e-3;  // 0.18 deg of angle noise per sample
  for (const bool zero_rate : {true, false}) {
    const OneSource o = one_source(spec, "reference_noise", kSeeds, zero_rate);
    EXPECT_NEAR(o.line_rel / o.spread_rel, 1.0, 0.2) << zero_rate;
    EXPECT_NEAR(o.combined_rel / o.spread_rel, 1.0, 0.2) << zero_rate;
  }
}

TEST(UncertaintyBudgetMonteCarlo, ReferenceScaleLineIsTheSpreadItCauses) {
  test::SyntheticSpec spec = quiet_spec();
  spec.static_trial_noise_V = 2e-3;
  const OneSource o = one_source(spec, "reference_scale", kSeeds);
  EXPECT_NEAR(o.line_rel / o.spread_rel, 1.0, 0.2);
  EXPECT_NEAR(o.combined_rel / o.spread_rel, 1.0, 0.2);
}

}  // namespace
}  // namespace gyrorig::calib
