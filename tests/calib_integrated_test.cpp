#include "gyrorig/calib/integrated.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "calib_synthetic.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

test::SyntheticSpec noise_free() {
  test::SyntheticSpec s;
  s.pot_noise_V = 0.0;
  s.lsb_V = 0.0;
  s.gyros[0].noise_V = 0.0;
  return s;
}

TEST(Integrated, ExactOnANoiseFreeSwing) {
  // With the Euler-Maclaurin end correction the trapezoid error (w h)^4 / 720 is ~1e-10 and
  // the quartic angle fit's (2 pi 0.05)^6 / 720 is ~1e-6 of one half swing's angle change.
  test::SyntheticSpec s = noise_free();
  s.gyros[0].swing_bias_V = 0.004;  // the bias during the swing differs from ZB
  const auto syn = test::make_synthetic(s, 1);
  const auto tps = find_turning_points(syn.input.t_s, syn.theta_deg, syn.omega_dps, 1001,
                                       syn.theta_deg.size(), 1.0);
  const auto hs = half_swings(syn.input.gyros[0].V, s.gyros[0].zb_V, syn.theta_deg, tps, 200.0, 14);
  ASSERT_GT(hs.duration_s.size(), 40);
  const IntegratedFit f = fit_integrated(hs, 0, hs.duration_s.size());
  EXPECT_NEAR(f.kc_V_per_dps / s.gyros[0].kc_V_per_dps, 1.0, 1e-6);
  EXPECT_NEAR(f.zero_bias_offset_V, 0.004, 1e-7);  // absorbed by the T column
  // Each half swing by itself: integral = Kc dtheta + e T.
  for (Eigen::Index k = 0; k < 5; ++k) {
    EXPECT_NEAR(hs.integral_Vs(k),
                s.gyros[0].kc_V_per_dps * hs.delta_theta_deg(k) + 0.004 * hs.duration_s(k),
                1e-6 * std::abs(hs.integral_Vs(k)));
  }
}

TEST(Integrated, TurningPointAngleIgnoresNoiseOnAverage) {
  // The quartic through 29 noisy samples of a cosine peak: unbiased, and with a spread near
  // sigma * sqrt(c00) where c00 ~ 0.14 for 29 points and 5 parameters (so ~0.37 sigma).
  Rng rng(3);
  const double w = 4.4, h = 0.005, sigma = 0.05;
  double s1 = 0, s2 = 0;
  const int trials = 2000;
  for (int k = 0; k < trials; ++k) {
    Eigen::VectorXd a(61);
    for (Eigen::Index i = 0; i < 61; ++i) {
      a(i) = 40.0 * std::cos(w * h * static_cast<double>(i - 30)) + sigma * rng.normal();
    }
    const double e = turning_point_angle_deg(a, 30, 14) - 40.0;
    s1 += e;
    s2 += e * e;
  }
  EXPECT_NEAR(s1 / trials, 0.0, 4.0 * 0.4 * sigma / std::sqrt(trials));
  EXPECT_LT(std::sqrt(s2 / trials), 0.5 * sigma);
}

TEST(Integrated, EndsMoveToTheGyrosZeroCrossing) {
  Eigen::VectorXd r(10);
  r << 5, 4, 3, 2, 1, -1, -2, -3, -4, -5;
  std::vector<TurningPoint> tps(1);
  tps[0].index = 2;
  EXPECT_EQ(align_to_zero_crossings(tps, r, 4)[0].index, 4);  // |1| < |-1|: sample 4
  EXPECT_EQ(align_to_zero_crossings(tps, r, 1)[0].index, 2);  // none within reach: kept
}

TEST(Integrated, TooFewHalfSwings) {
  HalfSwings h;
  h.integral_Vs = Eigen::VectorXd::Ones(1);
  h.delta_theta_deg = Eigen::VectorXd::Ones(1);
  h.duration_s = Eigen::VectorXd::Ones(1);
  EXPECT_THROW(fit_integrated(h, 0, 1), core::InputError);
}

}  // namespace
}  // namespace gyrorig::calib
