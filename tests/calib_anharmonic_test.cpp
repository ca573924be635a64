#include "gyrorig/calib/anharmonic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gyrorig/calib/bootstrap.hpp"
#include "support/rk4.hpp"

namespace gyrorig::calib {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

// theta'' = -w0^2 (sin(theta) + theta_f sign(theta')) - 2 zeta w0 theta' - c_q theta' |theta'|,
// released from rest at theta0 after rest_s, by RK4 at 1e-4 s (its error per step
// (w h)^5 / 120 ~ 2e-14, some 1e-10 rad over a minute; Coulomb's sign change inside a step
// costs more, 1e-4 s of a kink, and is what a logger sees anyway) and sampled at fs_Hz: the
// rate in deg/s.
struct Pendulum {
  double w0_rad_s = 4.78, zeta = 0.0088, theta0_deg = -40.0, rest_s = 2.0, duration_s = 60.0;
  double fs_Hz = 200.0;
  double coulomb_rad = 0.0, drag_per_rad = 0.0;
};

Eigen::VectorXd pendulum_rate_dps(const Pendulum& p) {
  const int substeps = static_cast<int>(std::lround(1e4 / p.fs_Hz));
  const double h = 1.0 / (p.fs_Hz * substeps);
  const auto n = static_cast<Eigen::Index>(std::lround(p.duration_s * p.fs_Hz));
  const auto rest = static_cast<Eigen::Index>(std::lround(p.rest_s * p.fs_Hz));
  Eigen::VectorXd rate = Eigen::VectorXd::Zero(n);
  double th = p.theta0_deg / kDegPerRad, om = 0.0;
  const auto acc = [&](double t, double o) {
    const double w2 = p.w0_rad_s * p.w0_rad_s, sign = o > 0.0 ? 1.0 : (o < 0.0 ? -1.0 : 0.0);
    return -w2 * (std::sin(t) + p.coulomb_rad * sign) - 2.0 * p.zeta * p.w0_rad_s * o -
           p.drag_per_rad * o * std::abs(o);
  };
  for (Eigen::Index i = rest; i < n; ++i) {
    rate(i) = om * kDegPerRad;
    for (int s = 0; s < substeps; ++s) testing::rk4_step(th, om, h, acc);
  }
  return rate;
}

constexpr double kKc = 0.0019, kZb = 1.5;

AnharmonicFit fit(const Eigen::VectorXd& V, const Eigen::VectorXd& V_crossings, double zero_V,
                  double hysteresis_V, double fs, Eigen::Index begin) {
  const GyroHalfSwings h =
      gyro_half_swings(V, V_crossings, zero_V, hysteresis_V, 0.0, fs, begin, V.size());
  return fit_anharmonic(h, AnharmonicOptions{});
}

TEST(Anharmonic, HalfPeriodIsTheEllipticIntegral) {
  // Small swings: pi / w0; at 40 deg 3.1 % longer (the series 1 + A^2/16 + 11 A^4/3072 +
  // 173 A^6/737280, whose next term is 1e-6 there).
  EXPECT_NEAR(pendulum_half_period_s(1e-6, 4.0), kPi / 4.0, 1e-12);
  const double a = 40.0 / kDegPerRad;
  EXPECT_NEAR(
      pendulum_half_period_s(a, 1.0) / kPi,
      1.0 + a * a / 16.0 + 11.0 * std::pow(a, 4) / 3072.0 + 173.0 * std::pow(a, 6) / 737280.0,
      2e-6);
  EXPECT_NEAR(pendulum_half_period_s(a, 1.0) / kPi - 1.0, 0.0313, 5e-4);
}

TEST(Anharmonic, ExactOnANoiseFreePhysicalPendulum) {
  // Damping's own term, a decaying half swing's period not quite the period at the mean of its
  // ends' amplitudes, goes as zeta^2: the undamped model reads Kc low by 3.1-3.6 zeta^2 over
  // this 40 deg swing (-1.4e-5 at zeta = 0.002, -2.5e-4 at the paper's 0.0088). The losses
  // fitted to the spans' decay take it off: zeta comes back to 1e-3, and Kc to 0.02 zeta^2,
  // the 200 Hz crossings' interpolation (4e-8 at zeta = 0.0005 in the derivation's study).
  // With the swing's bias 2 mV (1 deg/s) off the zero used, every crossing moves by
  // b / (w0^2 sin A_j), 18 ms at 5 deg, and every integral gains e T: both are in the model,
  // the crossings' shift at each one's own turning amplitude (at the half swing's mean it was
  // off by 0.3 zeta^2 of Kc here). Left is second order in b: the span between the crossings
  // is short of the one between turning points by b^2 / (2 w0^2 sin A) at each end, 1e-3 of a
  // 5 deg swing's at 1 deg/s, not modelled (anharmonic.cpp's spans_rad says why), and damping's
  // curvature of the rate at the turning point; measured -0.42 and +0.08 zeta^2 (without the
  // offset -0.010 and -0.0004 zeta^2), so 0.5 zeta^2 bounds it. As b^2, a hundredth of that at
  // the 0.1 deg/s the pipeline's swings run off their rest's zero.
  for (const double offset_V : {0.0, 0.002}) {
    for (const double zeta : {0.002, 0.0088}) {
      Pendulum p;
      p.zeta = zeta;
      const Eigen::VectorXd rate = pendulum_rate_dps(p);
      const Eigen::VectorXd V = (kKc * rate.array() + kZb + offset_V).matrix();
      const AnharmonicFit f = fit(V, V, kZb, 1e-4, p.fs_Hz, 1);
      ASSERT_TRUE(f.estimated) << f.absent_reason;
      ASSERT_TRUE(f.losses_corrected);
      EXPECT_NEAR(f.loss_zeta / zeta, 1.0, 1e-3);
      EXPECT_LT(f.losses_shift_rel, 3.6 * zeta * zeta);
      EXPECT_GT(f.losses_shift_rel, 3.0 * zeta * zeta);
      EXPECT_NEAR(f.kc_V_per_dps / kKc - 1.0, 0.0, (offset_V > 0.0 ? 0.5 : 0.02) * zeta * zeta)
          << zeta << " " << offset_V;
      // w0 is the damped small-swing frequency wn sqrt(1 - zeta^2).
      EXPECT_NEAR(f.omega0_rad_s / (p.w0_rad_s * std::sqrt(1.0 - zeta * zeta)), 1.0, 3e-6);
      EXPECT_NEAR(f.rate_offset_dps, offset_V / kKc, 1e-3);
      EXPECT_GT(f.half_swings, 80);
      // The first half swing runs from the first peak after the release to the next.
      EXPECT_GT(f.amplitude_max_deg, 40.0 * std::exp(-2.0 * kPi * zeta));
      EXPECT_LT(f.amplitude_max_deg, 40.0);
    }
  }
  // Without the correction, the undamped model's bias as measured above.
  Pendulum paper;
  const Eigen::VectorXd V = (kKc * pendulum_rate_dps(paper).array() + kZb).matrix();
  AnharmonicOptions plain;
  plain.correct_losses = false;
  const AnharmonicFit f =
      fit_anharmonic(gyro_half_swings(V, V, kZb, 1e-4, 0.0, 200.0, 1, V.size()), plain);
  ASSERT_TRUE(f.estimated);
  EXPECT_FALSE(f.losses_corrected);
  EXPECT_LT(f.kc_V_per_dps / kKc - 1.0, -3.0 * paper.zeta * paper.zeta);
  EXPECT_GT(f.kc_V_per_dps / kKc - 1.0, -3.6 * paper.zeta * paper.zeta);
  // Undamped, the swing keeps one amplitude: the curvature is not seen, and no number comes.
  Pendulum undamped;
  undamped.zeta = 0.0;
  undamped.duration_s = 20.0;
  const Eigen::VectorXd V0 = (kKc * pendulum_rate_dps(undamped).array() + kZb).matrix();
  EXPECT_FALSE(fit(V0, V0, kZb, 1e-4, undamped.fs_Hz, 1).estimated);
}

TEST(Anharmonic, TheCoulombKinkThroughTheCrossingFilterIsTakenOff) {
  // The paper rig's losses (theta_f 0.0192 deg, c_q 1.53e-3 per rad), and the crossings found
  // through a 21-tap moving mean: its sum |t| k(t) is 2 (1 + ... + 10) / 21 / 200 Hz = 26 ms,
  // so at a 4 deg turning point the zero comes theta_f 26 ms / sin 4 deg = 0.13 ms late. Told
  // that moment, the fit takes the lag off and Kc comes back to 0.05 zeta^2 (the filtered zero
  // of a kinked line is exact only while the kernel sees two straight lines, and its ends
  // reach 50 ms into the curving rate; measured +0.03 zeta^2); not told, the lag reads
  // as a flatter period curve and Kc comes out high by several zeta^2 (2.8). The unfiltered
  // crossings have a kink lag of their own: a line between the two samples around a kink
  // places its zero late by a (1 - a) 2 theta_f h / sin A, a the sample's phase, whose mean
  // is theta_f (h / 3) / sin A; so their error is the untold one times (h / 3) / 26 ms.
  Pendulum p;
  p.coulomb_rad = 0.0192 / kDegPerRad;
  p.drag_per_rad = 1.53e-3;
  const Eigen::VectorXd V = (kKc * pendulum_rate_dps(p).array() + kZb).matrix();
  const Eigen::Index n = V.size(), half = 10;
  Eigen::VectorXd filtered = V;
  for (Eigen::Index i = half; i + half < n; ++i) {
    filtered(i) = V.segment(i - half, 2 * half + 1).mean();
  }
  GyroHalfSwings h = gyro_half_swings(V, filtered, kZb, 1e-4, 0.0, p.fs_Hz, 1, n);
  const AnharmonicFit unfiltered = fit(V, V, kZb, 1e-4, p.fs_Hz, 1);
  const AnharmonicFit not_told = fit_anharmonic(h, AnharmonicOptions{});
  h.kink_lag_s = 2.0 * 55.0 / 21.0 / p.fs_Hz;
  const AnharmonicFit told = fit_anharmonic(h, AnharmonicOptions{});
  ASSERT_TRUE(unfiltered.estimated && not_told.estimated && told.estimated);
  const double z2 = p.zeta * p.zeta;
  const double not_told_err = not_told.kc_V_per_dps / kKc - 1.0;
  EXPECT_NEAR(told.kc_V_per_dps / kKc - 1.0, 0.0, 0.05 * z2);
  EXPECT_GT(not_told_err, 2.0 * z2);
  EXPECT_NEAR(unfiltered.kc_V_per_dps / kKc - 1.0,
              not_told_err * (1.0 / (3.0 * p.fs_Hz)) / h.kink_lag_s, 0.05 * z2);
  // The losses themselves, from the spans (the crossings' lag does not reach them).
  EXPECT_NEAR(told.loss_zeta / p.zeta, 1.0, 5e-3);
  EXPECT_NEAR(told.loss_coulomb_deg / 0.0192, 1.0, 2e-2);
  EXPECT_NEAR(told.loss_drag_per_rad / 1.53e-3, 1.0, 2e-2);
}

TEST(Anharmonic, AbsentWithTheReasonForASmallRelease) {
  // Released at 8 deg the period changes by 0.12 % over the whole swing.
  Pendulum p;
  p.theta0_deg = -8.0;
  const Eigen::VectorXd V = (kKc * pendulum_rate_dps(p).array() + kZb).matrix();
  const AnharmonicFit f = fit(V, V, kZb, 1e-4, p.fs_Hz, 1);
  EXPECT_FALSE(f.estimated);
  EXPECT_NE(f.absent_reason.find("below 10.0 deg"), std::string::npos) << f.absent_reason;
  // A flat gyro: no half swings at all.
  const AnharmonicFit none = fit(Eigen::VectorXd::Constant(2000, kZb),
                                 Eigen::VectorXd::Constant(2000, kZb), kZb, 1e-4, 200.0, 1);
  EXPECT_FALSE(none.estimated);
  EXPECT_NE(none.absent_reason.find("half swings"), std::string::npos);
}

TEST(Anharmonic, IntervalCoversOverNoisyTrials) {
  // White gyro noise of 1 mV per sample (three times the IDG-300's) found through a 5-point
  // moving mean, as the pipeline finds them through its ZPLP. Over 200 seeds the 95 %
  // interval holds the truth in 190 +- 3 sd (sd = sqrt(200 * 0.95 * 0.05) = 3.1): 181..199.
  Pendulum p;
  p.duration_s = 50.0;
  const Eigen::VectorXd rate = pendulum_rate_dps(p);
  const Eigen::Index n = rate.size();
  const Eigen::VectorXd clean = (kKc * rate.array() + kZb).matrix();
  const double noise_free = fit(clean, clean, kZb, 0.01, p.fs_Hz, 1).kc_V_per_dps / kKc - 1.0;
  int covered = 0;
  double sum = 0.0, sum2 = 0.0, sum_se = 0.0;
  const int trials = 200;
  for (int seed = 1; seed <= trials; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed));
    Eigen::VectorXd V(n);
    for (Eigen::Index i = 0; i < n; ++i) V(i) = kKc * rate(i) + kZb + 1e-3 * rng.normal();
    Eigen::VectorXd smooth = V;
    for (Eigen::Index i = 2; i + 2 < n; ++i) smooth(i) = V.segment(i - 2, 5).mean();
    const AnharmonicFit f = fit(V, smooth, kZb, 0.01, p.fs_Hz, 1);
    ASSERT_TRUE(f.estimated) << f.absent_reason;
    const double t = 1.96 + 2.4 / f.dof;  // t95 for these dof, to 1e-3
    const double err = f.kc_V_per_dps - kKc;
    if (std::abs(err) <= t * f.kc_std_error_V_per_dps) ++covered;
    sum += err / kKc;
    sum2 += err * err / (kKc * kKc);
    sum_se += f.kc_std_error_V_per_dps / kKc;
  }
  const double mean = sum / trials, sd = std::sqrt(sum2 / trials - mean * mean);
  EXPECT_GE(covered, 181);
  EXPECT_LE(covered, 199);
  EXPECT_LT(std::abs(mean - noise_free), 4.0 * sd / std::sqrt(trials));  // the noise adds none
  // Geyer's tau, never below 1 and noisy at 70 crossings, makes the SE about 1.15 of the
  // spread on white noise: conservative, not narrow.
  EXPECT_GT(sum_se / trials / sd, 0.9);
  EXPECT_LT(sum_se / trials / sd, 1.3);
  std::printf("coverage %d/%d, mean %+.4f %%, sd %.4f %%, mean SE %.4f %%\n", covered, trials,
              100 * mean, 100 * sd, 100 * sum_se / trials);
}

TEST(Anharmonic, TheBendTakenOffTheOutputLeavesTheScaleAtZeroRate) {
  // A gyro bent as V = ZB + k1 w + k3 w^3, 0.2 % of k1 at the swing's 180 deg/s peak: the
  // bent half swings read their amplitudes high by a fraction growing as A^2, which the fit
  // takes for a flatter period curve, so Kc comes out high. With beta = k3 / k1^3 taken off
  // the output the fit must give what a straight gyro gives on the same swing: the inverse is
  // taken to second order, its remainder 12 (beta u^2)^3 < 1e-7 at the peak (1.1e-8 measured).
  Pendulum p;
  const Eigen::VectorXd rate = pendulum_rate_dps(p);
  const double k3 = 0.002 * kKc / (180.0 * 180.0);
  const Eigen::VectorXd straight = (kKc * rate.array() + kZb).matrix();
  const Eigen::VectorXd bent = (straight.array() + k3 * rate.array().cube()).matrix();
  const double kc_straight = fit(straight, straight, kZb, 1e-4, p.fs_Hz, 1).kc_V_per_dps;
  const double kc_bent = fit(bent, bent, kZb, 1e-4, p.fs_Hz, 1).kc_V_per_dps;
  const Eigen::VectorXd off = without_output_bend(bent, kZb, k3 / std::pow(kKc, 3));
  const double kc_off = fit(off, off, kZb, 1e-4, p.fs_Hz, 1).kc_V_per_dps;
  EXPECT_GT(kc_bent / kc_straight - 1.0, 5e-4);  // the bend matters: +0.079 % measured
  EXPECT_NEAR(kc_off / kc_straight - 1.0, 0.0, 1e-7);
  // The inverse maps the zero to itself and a straight gyro's output to itself.
  EXPECT_EQ(without_output_bend(Eigen::VectorXd::Constant(3, kZb), kZb, 5.0)(1), kZb);
  EXPECT_EQ(without_output_bend(straight, kZb, 0.0), straight);
}

}  // namespace
}  // namespace gyrorig::calib
