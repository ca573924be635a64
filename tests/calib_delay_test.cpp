#include "gyrorig/calib/delay.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "calib_synthetic.hpp"

namespace gyrorig::calib {
namespace {

TEST(Delay, RecoversASubSampleLagOfAScaledInvertedCopy) {
  test::SyntheticSpec s;
  s.pot_noise_V = 0.0;
  s.lsb_V = 0.0;
  const auto syn = test::make_synthetic(s, 1);
  const double lag_s = 0.0123;  // 2.46 samples at 200 Hz
  Eigen::VectorXd sig(syn.omega_dps.size());
  for (Eigen::Index i = 0; i < sig.size(); ++i) {
    double th, om;
    test::damped_sine(s, syn.input.t_s(i) - lag_s, th, om);
    sig(i) = 1.35 - 0.00083 * om;  // the IDG-500: inverted, offset
  }
  const double d = estimate_delay_samples(syn.omega_dps, sig, 1100, 11000, 10);
  // A parabola through the peak of a ~cosine correlation: bias ~ (w h)^2 / 12 of a sample.
  EXPECT_NEAR(d, 2.46, 0.01);
  // Advancing by d undoes the lag to the interpolation error of a cubic, (w h)^4 ~ 2e-7.
  const Eigen::VectorXd back = advance_signal(sig, d);
  for (Eigen::Index i = 1100; i < 11000; i += 101) {
    EXPECT_NEAR(back(i), 1.35 - 0.00083 * syn.omega_dps(i), 0.00083 * 175 * 0.002);
  }
}

TEST(Delay, AdvanceIsExactForCubicsAndWholeShifts) {
  Eigen::VectorXd x(40);
  for (Eigen::Index i = 0; i < 40; ++i) {
    const double u = static_cast<double>(i);
    x(i) = 1 + 0.5 * u - 0.02 * u * u + 0.001 * u * u * u;
  }
  const Eigen::VectorXd y = advance_signal(x, 1.3);
  for (Eigen::Index i = 2; i < 36; ++i) {
    const double u = static_cast<double>(i) + 1.3;
    EXPECT_NEAR(y(i), 1 + 0.5 * u - 0.02 * u * u + 0.001 * u * u * u, 1e-12);
  }
  const Eigen::VectorXd z = advance_signal(x, -3.0);
  EXPECT_DOUBLE_EQ(z(10), x(7));
}

}  // namespace
}  // namespace gyrorig::calib
