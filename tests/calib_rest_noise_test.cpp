// A gyro's noise from a rest (calib/src/rest_noise.cpp) against closed forms: white noise of a
// known density gives its angle random walk, with an interval that covers at 95 %, alone and
// beside a flicker floor twice its size at 1 s (the IDG-300 preset's); filtered white noise
// keeps its density; white noise beside a rate random walk puts the Allan floor where the
// closed form does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gyrorig/calib/rest_noise.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/random.hpp"

namespace gyrorig::calib {
namespace {

constexpr double kScale = 2.0e-3, kZero = 1.5;

// A rest of `seconds` at rate_Hz: white rate noise of density n_dps_rtHz (per-sample sigma
// N sqrt(rate), the sensors' convention) and a rate random walk of k_dps_rts, in volts.
Eigen::VectorXd rest(std::uint64_t seed, double seconds, double rate_Hz, double n_dps_rtHz,
                     double k_dps_rts = 0.0) {
  const auto n = static_cast<Eigen::Index>(seconds * rate_Hz);
  core::RandomStream white(seed, "rest_noise_test", "white"), walk(seed, "rest_noise_test", "walk");
  Eigen::VectorXd r(n);
  white.fill_normal(r, n_dps_rtHz * std::sqrt(rate_Hz));
  double drift = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    drift += k_dps_rts / std::sqrt(rate_Hz) * walk.normal();
    r(i) += drift;
  }
  return (kZero + kScale * r.array()).matrix();
}

// N = 0.01 deg/s/sqrt(Hz) is 0.6 deg/sqrt(h). Ten minutes at 200 Hz: about 900 degrees of
// freedom at 1 s, a standard error of 2.4 %; each estimate must fall inside its own 95 %
// interval, and the interval's half-width is the chi-square's, not looser than 6 %. The fit
// starts at 3 samples (white noise: no correlation to wait out) and reaches shorter clusters
// than 1 s, so it holds more degrees of freedom than the single point.
TEST(RestNoise, WhiteNoiseGivesItsAngleRandomWalk) {
  const RestNoise r = rest_noise(rest(1, 600.0, 200.0, 0.01), 200.0, kScale);
  for (const Estimate* e : {&r.angle_random_walk_deg_per_rth, &r.sigma_1s_deg_per_rth}) {
    EXPECT_LE(e->ci95_lo, 0.6);
    EXPECT_GE(e->ci95_hi, 0.6);
    EXPECT_NEAR(e->std_error / e->value, 1.0 / std::sqrt(2.0 * e->dof), 1e-12);
    EXPECT_LT(e->ci95_hi / e->value - 1.0, 0.06);
  }
  EXPECT_NEAR(r.sigma_1s_deg_per_rth.dof, 3.0 * 120000.0 / 400.0, 3.0);  // 3 n / (2 m)
  EXPECT_EQ(r.angle_random_walk_tau_lo_s, 3.0 / 200.0);
  EXPECT_GT(r.angle_random_walk_deg_per_rth.dof, r.sigma_1s_deg_per_rth.dof);
}

// White noise alone has no floor: the curve falls to the rest's end, its last points
// scattering. Over 200 rests of ten minutes at most 5 % may read a floor (the test of a
// rise by two combined standard errors, made after the lowest point, errs about that often).
TEST(RestNoise, WhiteNoiseAloneHasNoFloor) {
  int floors = 0;
  for (int s = 1; s <= 200; ++s) {
    const RestNoise r = rest_noise(rest(std::uint64_t(s), 600.0, 200.0, 0.01), 200.0, kScale);
    floors += r.floor_reached;
    if (!r.floor_reached) {
      EXPECT_LE(r.bias_instability_tau_s, 60.0);  // ten clusters
    }
  }
  RecordProperty("false_floors", std::to_string(floors));
  EXPECT_LE(floors, 10);
}

// The interval's coverage over 1000 rests of a minute of white noise: 0.93 ... 0.97 is three
// binomial standard errors (sqrt(0.95 0.05 / 1000) = 0.0069) either side of 0.95. It tests
// the fit's variance under the overlapping points' covariance: weighing the points as
// independent would make the interval too narrow and cover less.
TEST(RestNoise, TheAngleRandomWalksIntervalCoversAt95Percent) {
  int covered = 0;
  const int seeds = 1000;
  for (int s = 1; s <= seeds; ++s) {
    const Estimate arw = rest_noise(rest(std::uint64_t(s), 60.0, 200.0, 0.01), 200.0, kScale)
                             .angle_random_walk_deg_per_rth;
    covered += arw.ci95_lo <= 0.6 && 0.6 <= arw.ci95_hi;
  }
  const double coverage = double(covered) / seeds;
  RecordProperty("coverage", std::to_string(coverage));
  EXPECT_GE(coverage, 0.93);
  EXPECT_LE(coverage, 0.97);
}

// White noise N and a rate random walk K: sigma^2 = N^2 / tau + K^2 tau / 3, lowest at
// tau* = sqrt(3) N / K with sigma^2 = 2 N K / sqrt(3). With tau* = 10 s over 2000 s of rest,
// the floor holds about 150 degrees of freedom (6 % on sigma), and the bottom is flat (sigma
// at 2 tau* is 1.06 of the floor): over 200 seeds the floor read 0.89 ... 1.14 of the closed
// form, at 6.3 ... 15.9 s, reached in all. 15 % and a factor 2.5 hold that spread.
TEST(RestNoise, TheFloorIsWhereTheClosedFormPutsIt) {
  const double N = 0.01, tau = 10.0, K = std::sqrt(3.0) * N / tau;
  const RestNoise r = rest_noise(rest(3, 2000.0, 50.0, N, K), 50.0, kScale);
  ASSERT_TRUE(r.floor_reached);
  const double floor = std::sqrt(2.0 * N * K / std::sqrt(3.0));
  EXPECT_NEAR(r.bias_instability_dps.value * 0.664 / floor, 1.0, 0.15);
  EXPECT_GT(r.bias_instability_tau_s, tau / 2.5);
  EXPECT_LT(r.bias_instability_tau_s, tau * 2.5);
  EXPECT_LT(r.bias_instability_dps.ci95_lo, r.bias_instability_dps.value);
  EXPECT_GT(r.bias_instability_dps.ci95_hi, r.bias_instability_dps.value);
}

// A flicker floor as the sensors build it (docs/sensors.md, "Bias instability"; calib may
// not link the sensors): first-order Gauss-Markov terms two a decade from 0.1 s to 1000 s,
// each of variance B^2 ln(r) / pi, exactly discretised at the sample rate.
struct Flicker {
  std::vector<double> tau_s;
  double sigma = 0.0;
};

Flicker flicker(double B) {
  Flicker f;
  const double ratio = std::sqrt(10.0);
  for (int i = 0; i <= 8; ++i) f.tau_s.push_back(0.1 * std::pow(ratio, i));
  f.sigma = B * std::sqrt(std::log(ratio) / 3.14159265358979323846);
  return f;
}

// Its Allan variance in closed form: for autocovariance q exp(-|s| / T) the double integral over
// a window t is I(t) = 2 q T (t - T (1 - exp(-t / T))), and sigma^2 = (4 I(tau) - I(2 tau)) /
// (2 tau^2) (the covariance of adjacent means).
double flicker_avar(const Flicker& f, double tau_s) {
  double sum = 0.0;
  for (const double T : f.tau_s) {
    auto I = [&](double w) { return 2.0 * f.sigma * f.sigma * T * (w + T * std::expm1(-w / T)); };
    sum += (4.0 * I(tau_s) - I(2.0 * tau_s)) / (2.0 * tau_s * tau_s);
  }
  return sum;
}

// A rest of white noise N and the flicker of B, in volts.
Eigen::VectorXd rest_with_floor(std::uint64_t seed, double seconds, double rate_Hz, double N,
                                double B) {
  Eigen::VectorXd v = rest(seed, seconds, rate_Hz, N);
  const Flicker f = flicker(B);
  core::RandomStream s(seed, "rest_noise_test", "flicker");
  for (const double T : f.tau_s) {
    const double rho = std::exp(-1.0 / (rate_Hz * T));
    const double drive = f.sigma * std::sqrt(-std::expm1(-2.0 / (rate_Hz * T)));
    double x = f.sigma * s.normal();
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      v(i) += kScale * x;
      x = rho * x + drive * s.normal();
    }
  }
  return v;
}

constexpr double kN = 0.01;              // 0.6 deg/sqrt(h), the IDG-300 preset's
constexpr double kB = 2.0 * kN / 0.664;  // the floor 0.664 B twice N / sqrt(1 s)
constexpr double kArw = 60.0 * kN;

// The test's flicker against its closed form: the closed form lies within 4 % of 0.664 B from
// 1 s to 100 s (docs/sensors.md), and a 4000 s record of it at 20 Hz reads it at 1 s and 10 s
// within three standard errors (flicker degrees of freedom: 1 % and 3 % on sigma).
TEST(RestNoise, TheTestsFlickerHasItsClosedFormFloor) {
  const Flicker f = flicker(kB);
  for (const double tau : {1.0, 3.0, 10.0, 30.0, 100.0}) {
    EXPECT_NEAR(std::sqrt(flicker_avar(f, tau)) / (0.664 * kB), 1.0, 0.04) << tau;
  }
  const Eigen::VectorXd v = rest_with_floor(7, 4000.0, 20.0, 0.0, kB);
  const auto curve = core::allan_deviation((v.array() - kZero).matrix() / kScale, 20.0, {20, 200});
  ASSERT_EQ(curve.size(), 2u);
  EXPECT_NEAR(curve[0].adev / std::sqrt(flicker_avar(f, 1.0)), 1.0, 0.03);
  EXPECT_NEAR(curve[1].adev / std::sqrt(flicker_avar(f, 10.0)), 1.0, 0.10);
}

// White noise beside a floor twice its size at 1 s (the IDG-300 preset's): over a minute the
// one point at 1 s holds both, sqrt(N^2 + F^2) (its interval holds that and not N), and the
// fit separates N, its interval holding 0.6.
TEST(RestNoise, TheFloorBesideTheWhiteTermLeavesTheArwInItsInterval) {
  const RestNoise r = rest_noise(rest_with_floor(1, 60.0, 200.0, kN, kB), 200.0, kScale);
  const double both = 60.0 * std::sqrt(kN * kN + flicker_avar(flicker(kB), 1.0));
  EXPECT_LE(r.sigma_1s_deg_per_rth.ci95_lo, both);
  EXPECT_GE(r.sigma_1s_deg_per_rth.ci95_hi, both);
  EXPECT_GT(r.sigma_1s_deg_per_rth.ci95_lo, kArw);
  EXPECT_LE(r.angle_random_walk_deg_per_rth.ci95_lo, kArw);
  EXPECT_GE(r.angle_random_walk_deg_per_rth.ci95_hi, kArw);
}

// Coverage on rests like the campaign's first (5 s at the logger's 200 Hz) with that floor,
// over 1000 seeds: 0.93 ... 0.97 is three binomial standard errors (0.0069) either side of
// 0.95. The mean of the estimates holds 0.6 within four of its standard errors (the spread
// over the seeds / sqrt(1000)): the fit is unbiased beside the floor.
// Over `seeds` rests drawn by `draw(seed)`: how often the ARW's interval holds 0.6, the mean of
// the estimates, and their spread.
struct Coverage {
  double coverage = 0.0, mean = 0.0, spread = 0.0;
};

template <class Draw>
Coverage arw_coverage(int seeds, Draw draw) {
  int covered = 0;
  double sum = 0.0, sum2 = 0.0;
  for (int s = 1; s <= seeds; ++s) {
    const Estimate arw =
        rest_noise(draw(std::uint64_t(s)), 200.0, kScale).angle_random_walk_deg_per_rth;
    covered += arw.ci95_lo <= kArw && kArw <= arw.ci95_hi;
    sum += arw.value;
    sum2 += arw.value * arw.value;
  }
  Coverage c;
  c.coverage = double(covered) / seeds;
  c.mean = sum / seeds;
  c.spread = std::sqrt((sum2 - seeds * c.mean * c.mean) / (seeds - 1));
  return c;
}

TEST(RestNoise, TheArwIntervalCoversBesideTheFloorOnShortRests) {
  const int seeds = 1000;
  const Coverage c =
      arw_coverage(seeds, [](std::uint64_t s) { return rest_with_floor(s, 5.0, 200.0, kN, kB); });
  RecordProperty("coverage", std::to_string(c.coverage));
  RecordProperty("mean", std::to_string(c.mean));
  EXPECT_GE(c.coverage, 0.93);
  EXPECT_LE(c.coverage, 0.97);
  EXPECT_NEAR(c.mean, kArw, 4.0 * c.spread / std::sqrt(double(seeds)));
}

// White noise through one pole (y_k = r y_(k-1) + (1 - r) w_k: unit gain at zero frequency, so
// the density stays N) with r = 0.5, over ten minutes at 200 Hz.
Eigen::VectorXd filtered_rest(std::uint64_t seed, double r) {
  Eigen::VectorXd v = rest(seed, 600.0, 200.0, kN);
  double y = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    y = r * y + (1.0 - r) * (v(i) - kZero);
    v(i) = kZero + y;
  }
  return v;
}

// At 10 samples its Allan variance falls 3 r / (m (1 - r^2)) = 20 % short of N^2 / tau (the
// point reads that within 5 % of N^2, its chi-square scatter being 1 %), so the fit must start
// later, at 3 r / ((1 - r^2) 0.01) = 200 samples, and then holds N: over 200 rests the interval
// covers at 0.90 ... 0.99 (three binomial standard errors, 0.015, either side of 0.95), and
// the mean holds 0.6 within four of its standard errors.
TEST(RestNoise, FilteredWhiteNoiseKeepsItsDensity) {
  const RestNoise one = rest_noise(filtered_rest(1, 0.5), 200.0, kScale);
  const auto at_10 = std::find_if(one.allan_dps.begin(), one.allan_dps.end(),
                                  [](const core::AllanPoint& p) { return p.tau_s == 0.05; });
  ASSERT_NE(at_10, one.allan_dps.end());
  EXPECT_NEAR(at_10->adev * at_10->adev * at_10->tau_s / (kN * kN), 0.8, 0.05);
  EXPECT_GT(one.angle_random_walk_tau_lo_s, 0.95);  // 199 or 251 samples
  const int seeds = 200;
  const Coverage c = arw_coverage(seeds, [](std::uint64_t s) { return filtered_rest(s, 0.5); });
  RecordProperty("coverage", std::to_string(c.coverage));
  RecordProperty("mean", std::to_string(c.mean));
  EXPECT_GE(c.coverage, 0.90);
  EXPECT_LE(c.coverage, 0.99);
  EXPECT_NEAR(c.mean, kArw, 4.0 * c.spread / std::sqrt(double(seeds)));
}

std::string message_of(const Eigen::VectorXd& v, double rate_Hz, double scale) {
  try {
    rest_noise(v, rate_Hz, scale);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(RestNoise, RefusesRestsItCannotRead) {
  Eigen::VectorXd v = rest(1, 10.0, 100.0, 0.01);
  EXPECT_EQ(message_of(v.head(250), 100.0, kScale),
            "rest noise: 250 samples at rest, at least 300 needed (three clusters of 1 s for the "
            "Allan deviation)");
  EXPECT_EQ(message_of(v, 0.0, kScale), "rest noise: the sample rate 0 Hz is not finite and > 0");
  EXPECT_EQ(message_of(v, 1e300, kScale),
            "rest noise: 1000 samples at rest, at least 3e+300 needed (three clusters of 1 s for "
            "the Allan deviation)");
  EXPECT_EQ(message_of(v, 100.0, 0.0),
            "rest noise: the scale factor 0 V/(deg/s) is not finite and nonzero");
  // Five seconds at 200 Hz whose neighbours correlate at 0.5: the fit would start at 200
  // samples, where the rest holds five clusters.
  const std::string short_filtered = message_of(filtered_rest(1, 0.5).head(1000), 200.0, kScale);
  EXPECT_EQ(short_filtered.rfind("rest noise: 1000 samples at rest hold fewer than 4 cluster sizes "
                                 "of 10 clusters from 2",
                                 0),
            0u)
      << short_filtered;
  EXPECT_NE(short_filtered.find("for the white term beside the floor"), std::string::npos);
  v(17) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of(v, 100.0, kScale), "rest noise: sample 17 is not finite");
}

}  // namespace
}  // namespace gyrorig::calib
