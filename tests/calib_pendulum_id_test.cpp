#include "gyrorig/calib/pendulum_id.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calib_synthetic.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {
namespace {

TEST(PendulumId, LogDecrementOnAClosedFormDampedSine) {
  test::SyntheticSpec s;
  s.zeta = 0.013;
  s.omega_n_rad_s = 4.1;
  s.theta_eq_deg = 1.2;
  s.pot_noise_V = 0.0;
  s.lsb_V = 0.0;
  const auto syn = test::make_synthetic(s, 1);
  const auto tps = find_turning_points(syn.input.t_s, syn.theta_deg, syn.omega_dps, 1001,
                                       syn.theta_deg.size(), 1.0);
  ASSERT_GT(tps.size(), 20u);
  // Turning points of the closed form are at t_r + k pi / wd exactly (omega ~ sin(wd tau)).
  const double wd = s.omega_n_rad_s * std::sqrt(1 - s.zeta * s.zeta);
  for (std::size_t k = 0; k < tps.size(); ++k) {
    // A parabola through three samples of a cosine peak: time error ~ (w h)^2 h / 24, ~1e-7 s.
    EXPECT_NEAR(tps[k].t_s, s.release_t_s + static_cast<double>(k + 1) * core::kPi / wd, 2e-6);
  }
  const PendulumId id = identify_pendulum(tps);
  EXPECT_NEAR(id.zeta, 0.013, 1e-6);
  EXPECT_NEAR(id.omega_n_rad_s, 4.1, 1e-6);
  EXPECT_NEAR(id.damped_period_s, 2 * core::kPi / wd, 1e-7);
  EXPECT_NEAR(id.equilibrium_deg, 1.2, 1e-4);
  // One value per full period: of the n - 1 peak-to-peak amplitudes, i against i + 2 for
  // i = 0, 2, ...; an empty list would pass the loop below.
  ASSERT_EQ(id.zeta_per_cycle.size(), (tps.size() - 2) / 2);
  for (double z : id.zeta_per_cycle) EXPECT_NEAR(z, 0.013, 1e-5);
}

TEST(PendulumId, SecondOrderModelSolvesItsEquation) {
  // theta'' + 2 zeta wn theta' + wn^2 (theta - eq) = 0 by central differences, theta(0) = -40,
  // theta'(0+) = 0.
  const double zeta = 0.02, wn = 4.4, eq = 0.5, h = 1e-4;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(20001, 0.0, 2.0);
  const Eigen::VectorXd x = second_order_response(t, 0.5, -40.0, eq, zeta, wn);
  for (Eigen::Index i = 5001; i < 20000; i += 97) {
    const double d1 = (x(i + 1) - x(i - 1)) / (2 * h),
                 d2 = (x(i + 1) - 2 * x(i) + x(i - 1)) / (h * h);
    EXPECT_NEAR(d2 + 2 * zeta * wn * d1 + wn * wn * (x(i) - eq), 0.0, 1e-3);  // O(h^2) * 40 w^4
  }
  EXPECT_DOUBLE_EQ(x(0), -40.0);
  // Released at rest: the first step moves by wn^2 (eq - theta0) h^2 / 2 (no h * omega0 term).
  EXPECT_NEAR((x(5001) - x(5000)) / h, 0.5 * wn * wn * (eq + 40.0) * h, 0.01 * wn * wn * 40 * h);
}

TEST(PendulumId, NoiseDoesNotSplitTurningPoints) {
  test::SyntheticSpec s;
  const auto syn = test::make_synthetic(s, 3);
  Eigen::VectorXd noisy_omega = syn.omega_dps;
  Rng rng(5);
  for (auto& w : noisy_omega) w += 0.5 * rng.normal();  // sign flicker near each turning point
  const auto tps = find_turning_points(syn.input.t_s, syn.theta_deg, noisy_omega, 1001,
                                       syn.theta_deg.size(), 1.0);
  for (std::size_t k = 1; k < tps.size(); ++k) {
    EXPECT_NEAR(tps[k].t_s - tps[k - 1].t_s, 0.714, 0.05);  // always half a period apart
  }
}

TEST(PendulumId, TooFewTurningPoints) {
  std::vector<TurningPoint> tps(3);
  EXPECT_THROW(identify_pendulum(tps), core::InputError);
}

}  // namespace
}  // namespace gyrorig::calib
