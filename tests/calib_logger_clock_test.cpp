#include "gyrorig/calib/logger_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

// A damped swing released at t0 from A degrees (held before), in true time.
struct Swing {
  double A = 40.0, s = 0.03, w = 4.4, t0 = 1.0;
  double theta(double t) const {
    const double u = std::max(0.0, t - t0);
    return A * std::exp(-s * u) * (std::cos(w * u) + s / w * std::sin(w * u));
  }
};

// A logger at 100 Hz on its own clock, t_logger = offset + rate * t_true, whose pot reads
// 2.5 V + 0.02 V/deg with white noise; a camera at 30 fps on the true clock from 0.5 s for
// `frames_s`, its angle with white noise.
struct Rig {
  double rate = 1.0 / 1.01, offset_s = 0.37;
  double logger_Hz = 100.0, record_s = 20.0, pot_noise_V = 2e-4;
  double fps = 30.0, frames_start_s = 0.5, frames_s = 10.0, theta_noise_deg = 0.02;
};

ClockFitInput make_input(const Rig& r, const Swing& sw, Rng& rng) {
  ClockFitInput in;
  const auto n = static_cast<Eigen::Index>(r.record_s * r.logger_Hz);
  in.t_s.resize(n);
  in.pot_V.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    in.t_s(i) = static_cast<double>(i) / r.logger_Hz;
    const double t_true = (in.t_s(i) - r.offset_s) / r.rate;
    in.pot_V(i) = 2.5 + 0.02 * sw.theta(t_true) + r.pot_noise_V * rng.normal();
  }
  const auto m = static_cast<Eigen::Index>(r.frames_s * r.fps);
  in.frame_t_s.resize(m);
  in.theta_deg.resize(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    in.frame_t_s(k) = r.frames_start_s + static_cast<double>(k) / r.fps;
    in.theta_deg(k) = sw.theta(in.frame_t_s(k)) + r.theta_noise_deg * rng.normal();
  }
  return in;
}

TEST(LoggerClock, FindsASlowClockAndAnOffsetWithoutNoise) {
  Rig r;
  r.pot_noise_V = 0.0, r.theta_noise_deg = 0.0;
  Rng rng(1);
  const LoggerClock c = fit_logger_clock(make_input(r, Swing{}, rng));
  // Only the pot's interpolation error is left: h^4 theta''''/384 ~ 1e-6 deg at 100 Hz.
  EXPECT_NEAR(c.rate, r.rate, 1e-7);
  EXPECT_NEAR(c.offset_s, r.offset_s, 1e-6);
  EXPECT_NEAR(c.rate_error_ppm(), (1.0 / 1.01 - 1.0) * 1e6, 0.1);
  EXPECT_LT(c.residual_rms_deg, 1e-4);
  EXPECT_EQ(c.frames_used, 300);
}

TEST(LoggerClock, TheRateErrorsStandardErrorMatchesItsScatterOverSeeds) {
  // The Gauss-Newton covariance against an independent measure: the rate's spread over 60
  // noisy repeats. With 60 repeats the sample sd is within 20 % of the true one at about 95 %.
  const Rig r;
  std::vector<double> z;
  double mean_std = 0.0;
  for (int seed = 1; seed <= 60; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed));
    const LoggerClock c = fit_logger_clock(make_input(r, Swing{}, rng));
    z.push_back(c.rate - r.rate);
    mean_std += c.rate_std / 60.0;
  }
  double m = 0.0, v = 0.0;
  for (double x : z) m += x / 60.0;
  for (double x : z) v += (x - m) * (x - m) / 59.0;
  EXPECT_LT(std::abs(m), 3.0 * std::sqrt(v / 60.0));  // unbiased
  EXPECT_NEAR(std::sqrt(v) / mean_std, 1.0, 0.2);
  // And far inside what item 8 asks: Kc to 0.05 % needs the rate to 500 ppm.
  EXPECT_LT(mean_std, 50e-6);
}

TEST(LoggerClock, AnExactClockComesOutExactWithinItsInterval) {
  Rig r;
  r.rate = 1.0, r.offset_s = 0.0;
  Rng rng(3);
  const LoggerClock c = fit_logger_clock(make_input(r, Swing{}, rng));
  EXPECT_LT(std::abs(c.rate - 1.0), 4.0 * c.rate_std);
  EXPECT_NEAR(c.offset_s, 0.0, 1e-3);
}

TEST(LoggerClock, WrongFixesAndMissingFixesAreLeftOut) {
  const Rig r;
  Rng rng(4);
  ClockFitInput in = make_input(r, Swing{}, rng);
  in.theta_deg(10) = std::numeric_limits<double>::quiet_NaN();
  in.theta_deg(100) += 15.0;  // a tracker locked onto something else for one frame
  in.theta_deg(200) -= 9.0;
  const LoggerClock c = fit_logger_clock(in);
  EXPECT_EQ(c.frames_used, 297);
  EXPECT_EQ(c.frames_rejected, 3);
  EXPECT_LT(std::abs(c.rate - r.rate), 4.0 * c.rate_std);
}

TEST(LoggerClock, RefusesFramesOfAnotherTrialAndFramesThatDoNotMove) {
  const Rig r;
  Rng rng(5);
  ClockFitInput in = make_input(r, Swing{}, rng);
  Swing other;
  other.w = 2.9;  // another rig's period
  for (Eigen::Index k = 0; k < in.theta_deg.size(); ++k)
    in.theta_deg(k) = other.theta(in.frame_t_s(k)) + 3.0 * std::sin(7.0 * static_cast<double>(k));
  EXPECT_THROW(fit_logger_clock(in), core::InputError);
  in.theta_deg.setConstant(5.0);
  EXPECT_THROW(fit_logger_clock(in), core::InputError);
  in.theta_deg.resize(10);
  EXPECT_THROW(fit_logger_clock(in), core::InputError);
}

TEST(LoggerClock, OnTheOutsideClockEveryTimeMovesAndTheSamplesStayUniform) {
  CalibrationInput in;
  in.t_s = Eigen::VectorXd::LinSpaced(101, 0.0, 1.0);
  in.pot_V = Eigen::VectorXd::Zero(101);
  in.rest_periods = {{0.1, 0.3, "held"}};
  in.release_t_s = 0.5;
  LoggerClock c;
  c.rate = 0.99, c.offset_s = 0.2;
  const CalibrationInput out = on_outside_clock(in, c);
  EXPECT_DOUBLE_EQ(out.t_s(0), -0.2 / 0.99);
  EXPECT_NEAR(out.t_s(100), 0.8 / 0.99, 1e-15);
  EXPECT_NEAR(out.t_s(51) - out.t_s(50), 0.01 / 0.99, 1e-15);
  EXPECT_DOUBLE_EQ(out.rest_periods[0].start_s, (0.1 - 0.2) / 0.99);
  EXPECT_DOUBLE_EQ(*out.release_t_s, 0.3 / 0.99);
  c.rate = 0.0;
  EXPECT_THROW(on_outside_clock(in, c), core::InputError);
}

}  // namespace
}  // namespace gyrorig::calib
