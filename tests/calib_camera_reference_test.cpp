#include "gyrorig/calib/camera_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A damped swing released from rest at angle A at t0 (held there before), with its exact
// rate: theta = A exp(-s u) (cos w u + s / w sin w u), theta' = -A (w + s^2 / w) exp(-s u)
// sin w u, u = t - t0, so the rate is continuous at release as on the rig. The gyro sees
// Kc * theta'(t - delay) + ZB + e (e: the bias is not what the rest period gave), the camera
// theta at its frame times.
struct Swing {
  double A = 40.0, s = 0.05, w = 4.4, t0 = 1.0;
  double theta(double t) const {
    const double u = std::max(0.0, t - t0);
    return A * std::exp(-s * u) * (std::cos(w * u) + s / w * std::sin(w * u));
  }
  double rate(double t) const {
    const double u = std::max(0.0, t - t0);
    return -A * (w + s * s / w) * std::exp(-s * u) * std::sin(w * u);
  }
};

struct Case {
  double kc = 0.002, zb = 1.23, swing_bias = 0.0015, delay = 0.004;
  double gyro_rate_Hz = 1000.0, fps = 30.0, duration_s = 10.0;
  double gyro_noise_V = 0.0, theta_noise_deg = 0.0;
  double cubic_V_per_dps3 = 0.0;  // the gyro's bend: V holds c omega^3 beside Kc omega
};

CameraReferenceInput make_input(const Case& c, const Swing& sw, Rng* rng) {
  CameraReferenceInput in;
  const auto ng = static_cast<Eigen::Index>(c.duration_s * c.gyro_rate_Hz) + 1;
  in.gyro_t_s.resize(ng);
  in.gyro_V.resize(ng);
  for (Eigen::Index i = 0; i < ng; ++i) {
    const double t = static_cast<double>(i) / c.gyro_rate_Hz;
    in.gyro_t_s(i) = t;
    const double w = sw.rate(t - c.delay);
    in.gyro_V(i) = c.zb + c.swing_bias + c.kc * w + c.cubic_V_per_dps3 * w * w * w +
                   (rng ? c.gyro_noise_V * rng->normal() : 0.0);
  }
  // Frames from 0.2 s to 0.2 s before the end, every 7th lost and a run of 10 (an occlusion).
  const auto nf = static_cast<Eigen::Index>((c.duration_s - 0.4) * c.fps);
  in.frame_t_s.resize(nf);
  in.theta_deg.resize(nf);
  for (Eigen::Index k = 0; k < nf; ++k) {
    const double t = 0.2 + static_cast<double>(k) / c.fps;
    in.frame_t_s(k) = t;
    const bool lost = k % 7 == 3 || (k >= 100 && k < 110);
    in.theta_deg(k) = lost ? kNaN : sw.theta(t) + (rng ? c.theta_noise_deg * rng->normal() : 0.0);
  }
  in.zero_bias_V = c.zb;
  in.delay_s = c.delay;
  return in;
}

TEST(CameraReference, IntegrateLinearIsExactForAPiecewiseLinearSignal) {
  // On an uneven grid a line's trapezoid integral is exact, partial end pieces included.
  Eigen::VectorXd t(5), y(5);
  t << 0.0, 0.1, 0.35, 0.4, 1.0;
  y = 2.0 * t.array() + 1.0;
  const double a = 0.05, b = 0.7;
  EXPECT_NEAR(integrate_linear(t, y, a, b), (b * b + b) - (a * a + a), 1e-14);
  EXPECT_NEAR(integrate_linear(t, y, 0.2, 0.2), 0.0, 1e-15);
  EXPECT_THROW(integrate_linear(t, y, -0.1, 0.5), core::InputError);
}

TEST(CameraReference, RecoversKcExactlyFromANoiseFreeSwingWithGaps) {
  // Noise free, the only error is the gyro's trapezoid rule at 1 kHz: (w h)^2 / 12 ~ 2e-6 of
  // each interval's integral. The T column takes the swing's bias shift; ZB cancels.
  const Case c;
  const Swing sw;
  const CameraReferenceInput in = make_input(c, sw, nullptr);
  const CameraScale r = camera_scale(in);
  EXPECT_NEAR(r.kc_V_per_dps.value / c.kc, 1.0, 1e-5);
  EXPECT_NEAR(r.zero_bias_offset_V, c.swing_bias, 1e-5 * c.swing_bias);
  const Eigen::Index nf = in.frame_t_s.size();
  Eigen::Index lost = 0;
  for (Eigen::Index k = 0; k < nf; ++k) lost += std::isfinite(in.theta_deg(k)) ? 0 : 1;
  EXPECT_EQ(r.frames_rejected, lost);
  EXPECT_EQ(r.frames_outside, 0);
  EXPECT_EQ(r.frames_used, nf - lost);
  EXPECT_EQ(r.intervals, nf - lost - 1);
  EXPECT_LT(r.kc_V_per_dps.std_error / c.kc, 1e-5);  // only the trapezoid error is left
}

TEST(CameraReference, TheGyroDelayMustBeCompensated) {
  // A lag d adds -Kc d (omega(b) - omega(a)) to each interval. Over short even intervals that
  // is in quadrature with dtheta and nearly cancels, but not over a gap (the 11-frame one
  // here, where both change a lot): uncompensated, 4 ms shifts Kc by more than 1e-3, a
  // hundred times the compensated error above.
  const Case c;
  const Swing sw;
  CameraReferenceInput in = make_input(c, sw, nullptr);
  in.delay_s = 0.0;
  EXPECT_GT(std::abs(camera_scale(in).kc_V_per_dps.value / c.kc - 1.0), 1e-3);
}

// A bend c omega^3 lifts the line's Kc over the swing's rates; the fit with the cubic beside
// the line gives the gyro's Kc at zero rate and c itself. Noise free, Kc to the trapezoid
// rule's 1e-5, where the line's Kc is 65 times that off, and c to 5e-3: the gyro's own rate
// holds its bend, so omega^3 reads 3 c omega^2 / Kc (0.2 %) high, which moves Kc by 1e-6.
// The 1 % of full scale at 500 deg/s of the paper's gyros, c = 0.01 Kc / 500^2.
TEST(CameraReference, TheCubicBesideTheLineGivesKcAtZeroRate) {
  Case c;
  c.cubic_V_per_dps3 = 0.01 * c.kc / (500.0 * 500.0);
  const CameraScale r = camera_scale(make_input(c, Swing{}, nullptr));
  EXPECT_GT(std::abs(r.kc_V_per_dps.value / c.kc - 1.0), 5e-4);
  EXPECT_NEAR(r.zero_rate_kc_V_per_dps.value / c.kc, 1.0, 1e-5);
  EXPECT_NEAR(r.cubic_V_per_dps3 / c.cubic_V_per_dps3, 1.0, 5e-3);
  // Without a bend the two agree, and the cubic is none.
  const CameraScale flat = camera_scale(make_input(Case{}, Swing{}, nullptr));
  EXPECT_NEAR(flat.zero_rate_kc_V_per_dps.value / c.kc, 1.0, 1e-5);
  EXPECT_LT(std::abs(flat.cubic_V_per_dps3), 1e-3 * c.cubic_V_per_dps3);
}

// A motion at one constant speed back and forth has omega^3 = R^2 omega: the cubic's column is
// the angle changes' times R^2 and no fit tells c from Kc. The zero-rate numbers are then NaN
// and the line is given all the same, exact.
TEST(CameraReference, WithoutARateSpreadTheZeroRateFitIsNaNAndTheLineStands) {
  const double R = 50.0, kc = 0.002, zb = 1.2;
  const auto tri = [&](double t) {  // +-R, turning every second, from -25 deg
    const double u = std::fmod(t, 2.0);
    return u < 1.0 ? -25.0 + R * u : 25.0 - R * (u - 1.0);
  };
  CameraReferenceInput in;
  const Eigen::Index ng = 10001;
  in.gyro_t_s = Eigen::VectorXd::LinSpaced(ng, 0.0, 10.0);
  in.gyro_V.resize(ng);
  for (Eigen::Index i = 0; i < ng; ++i) {
    const double t = in.gyro_t_s(i);
    in.gyro_V(i) = zb + kc * (std::fmod(t, 2.0) < 1.0 ? R : -R);
  }
  const Eigen::Index nf = 290;
  in.frame_t_s.resize(nf);
  in.theta_deg.resize(nf);
  for (Eigen::Index k = 0; k < nf; ++k) {
    in.frame_t_s(k) = 0.2 + static_cast<double>(k) / 30.0;
    in.theta_deg(k) = tri(in.frame_t_s(k));
  }
  in.zero_bias_V = zb;
  const CameraScale r = camera_scale(in);
  // The rate's step at each turn sits between two 1 ms samples: the trapezoid rule's error.
  EXPECT_NEAR(r.kc_V_per_dps.value / kc, 1.0, 1e-3);
  EXPECT_TRUE(std::isnan(r.zero_rate_kc_V_per_dps.value));
  EXPECT_TRUE(std::isnan(r.zero_rate_kc_V_per_dps.std_error));
  EXPECT_TRUE(std::isnan(r.cubic_V_per_dps3));
}

// Kc's standard error is the gyro's part and the fixes' part in quadrature, each the sandwich
// of its own term of the residuals' covariance; with the gyro's noise alone, the fixes' part is
// what its moment estimate leaves, a fraction of the gyro's. The other way round it is not: the
// fixes' noise telescopes out of Kc, so the sampling error it leaves in the gyro's moment, which
// does not telescope, outweighs it (0.03 deg: 3 times), and the split errs toward the gyro's
// part, which the combination counts as shared, never averaged down.
TEST(CameraReference, TheStandardErrorsPartsAreTheGyrosAndTheFixes) {
  Rng rng(21);
  Case both;
  both.gyro_noise_V = 0.002;
  both.theta_noise_deg = 0.005;
  const CameraScale r = camera_scale(make_input(both, Swing{}, &rng));
  EXPECT_NEAR(std::hypot(r.kc_gyro_std_V_per_dps, r.kc_optical_std_V_per_dps),
              r.kc_V_per_dps.std_error, 1e-12 * r.kc_V_per_dps.std_error);
  EXPECT_GT(r.kc_gyro_std_V_per_dps, 0.0);
  EXPECT_GT(r.kc_optical_std_V_per_dps, 0.0);
  EXPECT_NEAR(std::hypot(r.zero_rate_kc_gyro_std_V_per_dps, r.zero_rate_kc_optical_std_V_per_dps),
              r.zero_rate_kc_V_per_dps.std_error, 1e-12 * r.zero_rate_kc_V_per_dps.std_error);
  // omega and omega^3 share most of their variation over the swing: the cubic beside the line
  // widens Kc's error, as the zero-rate bound is wider than the line's.
  EXPECT_GT(r.zero_rate_kc_V_per_dps.std_error, r.kc_V_per_dps.std_error);
  Case gyro_only = both;
  gyro_only.theta_noise_deg = 0.0;
  const CameraScale g = camera_scale(make_input(gyro_only, Swing{}, &rng));
  EXPECT_LT(g.kc_optical_std_V_per_dps, 0.3 * g.kc_gyro_std_V_per_dps);
}

struct TrialStats {
  double coverage = 0, se_over_sd = 0, mean_bias = 0, mean_bias_limit = 0;
  double q_ratio = 0, optical_ratio = 0;
};

// 300 noisy trials of one case: how often the 95 % interval covers Kc, the mean SE over the
// trials' spread, the mean's bias and 4 standard errors of it, and the noise parts the
// residuals show over the ones put in (a trapezoid integral of white noise over T has
// variance sigma^2 h T; a fix's noise is Kc s_n).
TrialStats run_trials(const Case& c, std::uint64_t seed, bool zero_rate = false) {
  const Swing sw;
  Rng rng(seed);
  const int trials = 300;
  int covered = 0;
  double s1 = 0, s2 = 0, se_sum = 0, q_sum = 0, opt_sum = 0;
  for (int k = 0; k < trials; ++k) {
    const CameraScale r = camera_scale(make_input(c, sw, &rng));
    const Estimate& e = zero_rate ? r.zero_rate_kc_V_per_dps : r.kc_V_per_dps;
    const double v = e.value;
    covered += (e.ci95_lo <= c.kc && c.kc <= e.ci95_hi) ? 1 : 0;
    s1 += v;
    s2 += v * v;
    se_sum += e.std_error;
    q_sum += r.gyro_noise_V2s;
    opt_sum += r.optical_noise_Vs;
  }
  const double mean = s1 / trials;
  const double sd = std::sqrt((s2 - trials * mean * mean) / (trials - 1));
  TrialStats t;
  t.coverage = static_cast<double>(covered) / trials;
  t.se_over_sd = se_sum / trials / sd;
  t.mean_bias = mean / c.kc - 1.0;
  t.mean_bias_limit = 4.0 * sd / std::sqrt(trials) / c.kc;
  t.q_ratio = q_sum / trials / (c.gyro_noise_V * c.gyro_noise_V / c.gyro_rate_Hz);
  t.optical_ratio = opt_sum / trials / (c.kc * c.theta_noise_deg);
  return t;
}

// Coverage of 300 trials: binomial sd 1.3 %, so [0.91, 0.99] is about 3 sd around 0.95. The
// SE must match the trials' spread within 15 % (the sd of 300 samples is itself uncertain by
// 4 %), and the mean lie within 4 of its standard errors of Kc.
void expect_honest_interval(const TrialStats& t) {
  EXPECT_GE(t.coverage, 0.91);
  EXPECT_LE(t.coverage, 0.99);
  EXPECT_NEAR(t.se_over_sd, 1.0, 0.15);
  EXPECT_LT(std::abs(t.mean_bias), t.mean_bias_limit);
}

TEST(CameraReference, IntervalCoversTheTruthWithGyroAndCameraNoiseAlike) {
  // Gyro white noise 2 mV at 1 kHz and 0.005 deg optical noise: the two parts of each
  // interval's residual are of one size, so both moment estimates are tested (10 %: the
  // gyro part is what is left after the optical part is taken off, from ~270 intervals).
  Case c;
  c.gyro_noise_V = 0.002;
  c.theta_noise_deg = 0.005;
  const TrialStats t = run_trials(c, 11);
  expect_honest_interval(t);
  EXPECT_NEAR(t.q_ratio, 1.0, 0.1);
  EXPECT_NEAR(t.optical_ratio, 1.0, 0.1);
}

// With the paper gyros' 1 % FS bend the line's Kc is off Kc by 6.5e-4; the fit with the cubic
// beside it is not, and its interval (the same sandwich over three columns) covers Kc at zero
// rate.
TEST(CameraReference, TheZeroRateIntervalCoversKcUnderABend) {
  Case c;
  c.gyro_noise_V = 0.002;
  c.theta_noise_deg = 0.005;
  c.cubic_V_per_dps3 = 0.01 * c.kc / (500.0 * 500.0);
  expect_honest_interval(run_trials(c, 13, true));
}

TEST(CameraReference, IntervalCoversTheTruthWhenTheCameraNoiseDominates) {
  // 0.03 deg optical noise: it telescopes out of Kc almost wholly (an OLS SE, blind to the
  // shared endpoints, would be far too wide), and uncorrected its errors in variables would
  // bias Kc by -2 s_n^2 / mean(dtheta^2) ~ -1e-4 (mean dtheta^2 ~ 15 deg^2 here), several of
  // the mean's standard errors (2e-5); corrected, the mean is unbiased.
  Case c;
  c.gyro_noise_V = 0.001;
  c.theta_noise_deg = 0.03;
  const TrialStats t = run_trials(c, 12);
  expect_honest_interval(t);
  EXPECT_NEAR(t.optical_ratio, 1.0, 0.05);
}

TEST(CameraReference, RefusesTooFewFixesAndNoSwing) {
  const Case c;
  const Swing sw;
  CameraReferenceInput in = make_input(c, sw, nullptr);
  for (Eigen::Index k = 9; k < in.theta_deg.size(); ++k) in.theta_deg(k) = kNaN;
  EXPECT_THROW(camera_scale(in), core::InputError);

  Swing still = sw;
  still.A = 0.0;
  EXPECT_THROW(camera_scale(make_input(c, still, nullptr)), core::InputError);

  CameraReferenceInput bad = make_input(c, sw, nullptr);
  bad.theta_deg.conservativeResize(bad.theta_deg.size() - 1);
  EXPECT_THROW(camera_scale(bad), core::InputError);
}

}  // namespace
}  // namespace gyrorig::calib
