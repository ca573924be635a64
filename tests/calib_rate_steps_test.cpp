// The rate table's IEEE estimates (calib/src/rate_steps.cpp) on synthetic recordings with a
// known scale, bias and noise: the line against an independent least-squares solve, the
// intervals' coverage over seeds, and the position method over whole turns.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "calib_rate_recording.hpp"
#include "gyrorig/calib/distributions.hpp"
#include "gyrorig/calib/rate_steps.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/random.hpp"

namespace gyrorig::calib {
namespace {

using namespace test;  // the synthetic recordings (calib_rate_recording.hpp)

TEST(RateSteps, TheLineIsTheLeastSquaresLineOfTheStepMeans) {
  const StepRecording r = step_recording(3, 2e-3, 1e-4, 2e-7);
  const RateStepFit fit = fit_rate_steps(r.t_s, r.V, r.windows);
  ASSERT_EQ(fit.steps.size(), 12u);
  // Independently: the means by direct selection, the line by Householder QR, the standard
  // errors from (X'X)^-1 times the random variance of a mean: twice that of the +- pairs'
  // half-differences about an odd cubic (6 pairs, 4 dof).
  Eigen::MatrixXd X(12, 2);
  Eigen::VectorXd y(12);
  for (int i = 0; i < 12; ++i) {
    const auto& w = r.windows[static_cast<std::size_t>(i)];
    double sum = 0.0;
    int count = 0;
    for (Eigen::Index k = 0; k < r.t_s.size(); ++k) {
      if (r.t_s(k) >= w.t0_s && r.t_s(k) <= w.t1_s) {
        sum += r.V(k);
        ++count;
      }
    }
    EXPECT_EQ(fit.steps[static_cast<std::size_t>(i)].samples, count);
    X(i, 0) = w.rate_dps;
    X(i, 1) = 1.0;
    y(i) = sum / count;
  }
  const Eigen::Vector2d beta = X.householderQr().solve(y);
  const Eigen::VectorXd res = y - X * beta;
  Eigen::MatrixXd P(6, 2);
  Eigen::VectorXd d(6);
  for (int j = 0; j < 6; ++j) {  // the steps alternate +x, -x
    const double x = X(2 * j, 0);
    P.row(j) << x, x * x * x;
    d(j) = 0.5 * (y(2 * j) - y(2 * j + 1));
  }
  const Eigen::VectorXd res_d = d - P * P.householderQr().solve(d);
  const Eigen::Matrix2d cov = (X.transpose() * X).inverse() * (2.0 * res_d.squaredNorm() / 4.0);
  EXPECT_NEAR(fit.scale_V_per_dps.value, beta(0), 1e-15);
  EXPECT_NEAR(fit.bias_V.value, beta(1), 1e-12);
  EXPECT_NEAR(fit.scale_V_per_dps.std_error, std::sqrt(cov(0, 0)), 1e-17);
  EXPECT_NEAR(fit.bias_V.std_error, std::sqrt(cov(1, 1)), 1e-14);
  EXPECT_EQ(fit.scale_V_per_dps.dof, 4.0);
  EXPECT_NEAR(fit.line_residual_std_V, std::sqrt(res.squaredNorm() / 10.0), 1e-15);
  const double t95 = student_t_quantile(0.975, 4.0);
  EXPECT_NEAR(fit.scale_V_per_dps.ci95_hi - beta(0), t95 * std::sqrt(cov(0, 0)), 1e-15);
  double max_ppm = 0.0;
  for (int i = 0; i < 12; ++i) max_ppm = std::max(max_ppm, std::abs(res(i)) / (beta(0) * 300.0));
  EXPECT_NEAR(fit.max_residual_ppm_fs, max_ppm * 1e6, 1e-6);
}

// The line's slope of kScale (x + c x^3) over the commanded rates: what a perfect fit finds.
double line_truth(double cubic_per_dps2) {
  double sxx = 0.0, sxy = 0.0;
  for (double x : kRates) {  // symmetric: the mean rate is zero
    sxx += x * x;
    sxy += x * kScale * (x + cubic_per_dps2 * x * x * x);
  }
  return sxy / sxx;
}

// With a gyro's cubic bend beside the noise and the table's rate error: the bend is no
// random error of the line, whose interval must still cover the line's truth at 95 %.
TEST(RateSteps, TheIntervalCoversAt95PercentOverSeeds) {
  const double cubic = 2e-8, truth = line_truth(cubic);
  int covered = 0;
  const int seeds = 1000;
  for (int s = 1; s <= seeds; ++s) {
    const StepRecording r = step_recording(std::uint64_t(s), 2e-3, 2e-5, cubic);
    const RateStepFit fit = fit_rate_steps(r.t_s, r.V, r.windows);
    covered += fit.scale_V_per_dps.ci95_lo <= truth && truth <= fit.scale_V_per_dps.ci95_hi;
  }
  const double coverage = double(covered) / seeds;
  EXPECT_GE(coverage, 0.93);
  EXPECT_LE(coverage, 0.97);
}

TEST(RateSteps, RefusesWindowsItCannotAverage) {
  StepRecording r = step_recording(1, 1e-3, 0.0);
  auto message = [&](const std::vector<RateStepWindow>& w) {
    try {
      fit_rate_steps(r.t_s, r.V, w);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({r.windows[0], r.windows[1]}),
            "rate table: 2 rate steps, at least 3 needed for a line with an uncertainty");
  auto beyond = r.windows;
  beyond[2] = {20.0, 1e4, 1e4 + 5.0};
  EXPECT_EQ(message(beyond),
            "rate step 2 [10000, 10005] s: 0 samples in the recording, at least 2 needed");
  auto same = r.windows;
  for (auto& w : same) w.rate_dps = 50.0;
  EXPECT_EQ(message(same), "rate table: the steps need two distinct rates");
  r.V(static_cast<Eigen::Index>(r.windows[4].t0_s * kRate_Hz) + 3) =
      std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(r.windows).find("rate step 4 ["), std::string::npos);
}

// Out and back by `turns` at 90 deg/s with 1 s cosine ramps, `pairs` times; the rate is exact,
// the noise white, and with wander_V the bias steps by a fresh N(0, wander_V) over each
// move's window (a bias that wanders between moves and that the rests cannot show).
struct TurnRecording {
  Eigen::VectorXd t_s, V;
  std::vector<TurnWindow> moves;
  std::vector<RateStepWindow> rests;
};

TurnRecording turn_recording(std::uint64_t seed, int turns, double noise_V, int pairs = 1,
                             double wander_V = 0.0) {
  const double r = 90.0, ramp = 1.0, hold = (360.0 * turns - r * ramp) / r, rest = 4.0;
  const double move = 2.0 * ramp + hold, end = (2 * pairs + 1) * rest + 2 * pairs * move;
  const int count = 2 * pairs;
  const auto n = static_cast<Eigen::Index>(end * kRate_Hz);
  TurnRecording rec;
  rec.t_s = Eigen::VectorXd::LinSpaced(n, 0.0, double(n - 1) / kRate_Hz);
  rec.V.resize(n);
  auto rate = [&](double t) {
    for (int m = 0; m < count; ++m) {
      const double t0 = rest + m * (move + rest), sign = m % 2 == 0 ? 1.0 : -1.0;
      const double x = t - t0;
      if (x < 0.0 || x > move) continue;
      if (x < ramp) return sign * r * 0.5 * (1.0 - std::cos(M_PI * x / ramp));
      if (x > ramp + hold)
        return sign * r * 0.5 * (1.0 + std::cos(M_PI * (x - ramp - hold) / ramp));
      return sign * r;
    }
    return 0.0;
  };
  for (Eigen::Index k = 0; k < n; ++k) rec.V(k) = kBias + kScale * rate(rec.t_s(k));
  core::RandomStream rng(seed, "rate_steps_test", "turns");
  rng.add_normal(rec.V, noise_V);
  for (int m = 0; m < count; ++m) {
    const double t0 = rest + m * (move + rest);
    rec.moves.push_back(
        {t0 - rest / 2.0, t0 + move + rest / 2.0, (m % 2 == 0 ? 360.0 : -360.0) * turns});
  }
  if (wander_V > 0.0) {
    Eigen::VectorXd step(count);
    rng.fill_normal(step, wander_V);
    for (Eigen::Index k = 0; k < n; ++k) {
      for (int m = 0; m < count; ++m) {
        const auto& w = rec.moves[static_cast<std::size_t>(m)];
        if (rec.t_s(k) >= w.t0_s && rec.t_s(k) < w.t1_s) rec.V(k) += step(m);
      }
    }
  }
  rec.rests = {{0.0, 0.0, rest - 0.5}, {0.0, end - rest + 0.5, end - 0.1}};
  return rec;
}

TEST(RateSteps, WholeTurnsGiveTheScaleAndItsIntervalCovers) {
  const TurnRecording one = turn_recording(1, 3, 0.0);
  const TurnsFit exact = fit_turns(one.t_s, one.V, one.moves, one.rests);
  // Noise-free: only the trapezoid's error over the ramps, far below a ppm.
  EXPECT_NEAR(exact.scale_V_per_dps.value / kScale - 1.0, 0.0, 1e-7);
  EXPECT_NEAR(exact.bias_V.value, kBias, 1e-9);
  int covered = 0;
  const int seeds = 1000;
  for (int s = 1; s <= seeds; ++s) {
    const TurnRecording r = turn_recording(std::uint64_t(s), 3, 5e-3);
    const TurnsFit fit = fit_turns(r.t_s, r.V, r.moves, r.rests);
    covered += fit.scale_V_per_dps.ci95_lo <= kScale && kScale <= fit.scale_V_per_dps.ci95_hi;
  }
  const double coverage = double(covered) / seeds;
  EXPECT_GE(coverage, 0.93);
  EXPECT_LE(coverage, 0.97);
  // One direction only cannot tell the scale from the bias.
  TurnRecording same = one;
  same.moves[1].angle_deg = same.moves[0].angle_deg;
  same.moves[1].t1_s = same.moves[1].t0_s + (same.moves[0].t1_s - same.moves[0].t0_s);
  EXPECT_THROW(fit_turns(same.t_s, same.V, same.moves, same.rests), core::InputError);
}

// With more moves than the two unknowns, the moves' own residuals carry a bias that wanders
// between them. Four out-and-back pairs (6 residual dof), the wander's share of each
// integral 3.5 times the white noise's: the interval from the residuals is exact Student's t
// here (every move's window equally long, so every integral's variance is the same), and
// covers at 0.95 +- 0.02 over 1000 seeds (3 binomial sds: 0.007 each); the rests' white noise
// alone (what two moves can give) covers far less. With white noise only the larger of the
// two still covers: above 0.93, and under 0.985, the larger's price (the residuals rule on
// the draws where they scatter high by chance, then with t(6)'s wider factor).
TEST(RateSteps, MoreMovesThanTwoTakeTheWanderingBiasFromTheirResiduals) {
  const int seeds = 1000;
  int covered = 0, covered_white = 0, residual_ruled = 0, covered_no_wander = 0;
  for (int s = 1; s <= seeds; ++s) {
    const TurnRecording r = turn_recording(std::uint64_t(s), 3, 5e-3, 4, 3e-4);
    const TurnsFit fit = fit_turns(r.t_s, r.V, r.moves, r.rests);
    ASSERT_EQ(fit.residual_dof, 6);
    covered += fit.scale_V_per_dps.ci95_lo <= kScale && kScale <= fit.scale_V_per_dps.ci95_hi;
    residual_ruled += fit.scale_V_per_dps.dof == 6.0;
    // Independently, the white noise's standard error: equal windows and angles summing to
    // zero make the scale's variance sigma^2 dt / sum(A^2 / T).
    double aa = 0.0;
    for (const auto& m : r.moves) aa += m.angle_deg * m.angle_deg / (m.t1_s - m.t0_s);
    const double se_white = fit.noise_V * std::sqrt(1.0 / kRate_Hz / aa);
    covered_white += std::abs(fit.scale_V_per_dps.value - kScale) <= 1.959964 * se_white;
    const TurnRecording w = turn_recording(std::uint64_t(s), 3, 5e-3, 4);
    const TurnsFit white = fit_turns(w.t_s, w.V, w.moves, w.rests);
    covered_no_wander +=
        white.scale_V_per_dps.ci95_lo <= kScale && kScale <= white.scale_V_per_dps.ci95_hi;
  }
  EXPECT_GE(double(covered) / seeds, 0.93);
  EXPECT_LE(double(covered) / seeds, 0.97);
  EXPECT_GE(residual_ruled, 990);  // the wander's variance is 12 times the white's
  EXPECT_LT(double(covered_white) / seeds, 0.6);
  EXPECT_GE(double(covered_no_wander) / seeds, 0.93);
  EXPECT_LE(double(covered_no_wander) / seeds, 0.985);
}

}  // namespace
}  // namespace gyrorig::calib
