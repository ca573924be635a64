#include "swing_detection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calib_synthetic.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

using Eigen::Index;
using std::numbers::pi;

// omega = 100 sin(pi (t - 5)) deg/s for 5 <= t < 25 s, else 0: |omega| > 20 first at
// t = 5 + asin(0.2) / pi and last at t = 25 - asin(0.2) / pi.
TEST(SwingDetection, ASineBurstStartsAndEndsWhereItCrossesTheThreshold) {
  const double fs = 200.0;
  const Index n = 6000;
  Eigen::VectorXd omega = Eigen::VectorXd::Zero(n);
  for (Index i = 1000; i < 5000; ++i) omega(i) = 100.0 * std::sin(pi * (double(i) / fs - 5.0));
  std::vector<char> at_rest(static_cast<std::size_t>(n), 0);
  for (Index i = 0; i < 980; ++i) at_rest[static_cast<std::size_t>(i)] = 1;
  for (Index i = 5200; i < n; ++i) at_rest[static_cast<std::size_t>(i)] = 1;
  const Swing sw = detect_swing(omega, at_rest, 50, fs, 20.0);
  const double t_cross = std::asin(0.2) / pi;
  EXPECT_EQ(sw.begin, static_cast<Index>(std::ceil((5.0 + t_cross) * fs)));
  EXPECT_EQ(sw.end, static_cast<Index>(std::floor((25.0 - t_cross) * fs)) + 1);
  EXPECT_EQ(sw.motion_end, 5200);
  EXPECT_NEAR(sw.peak_rate_dps, 100.0, 1e-9);  // t = 5.5 s is a sample
}

TEST(SwingDetection, TheRecordingsEndsAndTheRestWindowsAreNotTheSwing) {
  const double fs = 200.0;
  const Index n = 2000;
  Eigen::VectorXd omega = Eigen::VectorXd::Constant(n, 50.0);
  std::vector<char> at_rest(static_cast<std::size_t>(n), 0);
  for (Index i = 1500; i < 1600; ++i) at_rest[static_cast<std::size_t>(i)] = 1;
  const Swing sw = detect_swing(omega, at_rest, 50, fs, 20.0);
  EXPECT_EQ(sw.begin, 50);
  EXPECT_EQ(sw.end, 1950);         // past the rest window: the threshold alone decides
  EXPECT_EQ(sw.motion_end, 1950);  // no rest window after the last sample above it
  omega.tail(n - 449).setZero();   // 2 s above the threshold is the least
  EXPECT_THROW(detect_swing(omega, at_rest, 50, fs, 20.0), core::InputError);
}

// The synthetic swing is the paper's model in closed form, so the turning points are where
// sin(wd tau) = 0: tau_k = k pi / wd, at theta_eq + A (-1)^k exp(-sigma tau_k).
TEST(SwingDetection, TurningPointsAndModelOfANoiselessDampedSine) {
  test::SyntheticSpec spec;
  const auto syn = test::make_synthetic(spec, 1);
  const auto& t = syn.input.t_s;
  std::vector<char> at_rest(static_cast<std::size_t>(t.size()), 0);
  for (Index i = 0; i <= 980; ++i) at_rest[static_cast<std::size_t>(i)] = 1;
  const Swing sw = detect_swing(syn.omega_dps, at_rest, 50, spec.fs_Hz, 20.0);
  RestSamples rest;
  rest.windows = {std::vector<Index>(981)};
  for (Index i = 0; i <= 980; ++i) rest.windows[0][static_cast<std::size_t>(i)] = i;
  const PendulumFit fit =
      fit_pendulum({t, syn.theta_deg, syn.theta_deg, syn.omega_dps}, sw, rest, std::nullopt);
  const double sigma = spec.zeta * spec.omega_n_rad_s;
  const double wd = spec.omega_n_rad_s * std::sqrt(1.0 - spec.zeta * spec.zeta);
  const double A = spec.theta0_deg - spec.theta_eq_deg;
  ASSERT_GT(fit.turning_points.size(), 20u);
  for (std::size_t k = 0; k < fit.turning_points.size(); ++k) {
    const double tau = double(k + 1) * pi / wd;
    // A parabola through three samples of a cosine, w h = 0.022 rad apart, misplaces its
    // vertex by about (w h)^2 / 12 of the sample offset (1e-7 s) and its height by about
    // A (w h)^4 / 24 (1e-6 deg): the tolerances leave room for the damping's asymmetry.
    EXPECT_NEAR(fit.turning_points[k].t_s, spec.release_t_s + tau, 1e-4) << k;
    EXPECT_NEAR(fit.turning_points[k].angle_deg,
                spec.theta_eq_deg + A * std::pow(-1.0, double(k + 1)) * std::exp(-sigma * tau),
                1e-3)
        << k;
  }
  EXPECT_TRUE(fit.release_estimated);
  EXPECT_NEAR(fit.release_t_s, spec.release_t_s, 1e-3);
  EXPECT_EQ(fit.release_angle_deg, spec.theta0_deg);  // every rest sample holds it exactly
  EXPECT_NEAR(fit.pendulum.zeta, spec.zeta, 1e-4);
  EXPECT_NEAR(fit.pendulum.omega_n_rad_s, spec.omega_n_rad_s, 1e-4);
  EXPECT_LT(fit.pendulum.model_rms_error_deg, 0.05);
  EXPECT_LT(fit.pendulum.model_rms_error_first_10s_deg, 0.05);
  EXPECT_EQ(fit.model_angle_deg.size(), t.size());
}

}  // namespace
}  // namespace gyrorig::calib
