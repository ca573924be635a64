// The integrated form's part of the bootstrap: prefix sums that add up to the fit's sums over
// any run of half swings, and replicates corrected to zero rate with the resampling's own bend
// taken out, against a closed form of a noiseless bent gyro.
#include "half_swing_bootstrap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gyrorig::calib {
namespace {

// Half swings of a decaying swing: each one's integral of V dt for V = kc omega + c omega^3,
// with omega a half sine of the half swing's amplitude (the integral of omega^3 dt over it is
// (2/3) peak^2 dtheta).
HalfSwings decaying_half_swings(int n, double kc, double cubic_V_per_dps3) {
  HalfSwings h;
  h.integral_Vs.resize(n);
  h.delta_theta_deg.resize(n);
  h.duration_s.setConstant(n, 0.66);
  for (int k = 0; k < n; ++k) {
    const double dtheta = (k % 2 == 0 ? 1.0 : -1.0) * 80.0 * std::exp(-0.02 * k);
    const double peak_dps = std::abs(dtheta) * std::numbers::pi / (2.0 * 0.66);
    h.delta_theta_deg(k) = dtheta;
    h.integral_Vs(k) = kc * dtheta + cubic_V_per_dps3 * (2.0 / 3.0) * peak_dps * peak_dps * dtheta;
  }
  return h;
}

TEST(HalfSwingBootstrap, PrefixSumsAddUpToTheFitsSumsOverAnyRun) {
  const HalfSwings h = decaying_half_swings(20, 2e-3, 0.0);
  const auto prefix = half_swing_prefix(h, 3, 17);
  ASSERT_EQ(prefix.size(), 15u);
  const IntegratedSums run = prefix[11] - prefix[4];  // half swings [7, 14)
  const IntegratedSums want = integrated_sums(h, 7, 14);
  EXPECT_NEAR(run.dd, want.dd, 1e-9 * want.dd);
  EXPECT_NEAR(run.Id, want.Id, 1e-9 * std::abs(want.Id));
  EXPECT_NEAR(run.TT, want.TT, 1e-12);
}

TEST(HalfSwingBootstrap, TheResamplingsOwnBendIsTakenOutOfEachReplicate) {
  // A noiseless gyro with a cubic: each block of half swings gives Kc + c beta*, beta* the
  // block's own slope of omega^3 on omega (of the cubes). Taking c (beta* - beta) out leaves
  // every replicate at the zero-rate Kc; leaving it in scatters them by the bend alone.
  const double kc = 2e-3, c_V_per_dps3 = 2e-10, peak_dps = 200.0;
  const HalfSwings v = decaying_half_swings(40, kc, c_V_per_dps3);
  const HalfSwings cubes = decaying_half_swings(40, 0.0, 1.0);
  const double beta_all = fit_integrated(cubes, 0, 40).kc_V_per_dps;
  const double kc_int = fit_integrated(v, 0, 40).kc_V_per_dps;
  EXPECT_NEAR(kc_int, kc + c_V_per_dps3 * beta_all, 1e-12);
  ZeroRateBend bend;
  bend.c_u_V = c_V_per_dps3 * std::pow(peak_dps, 3);
  bend.peak_dps = peak_dps;
  bend.g_integrated = beta_all / std::pow(peak_dps, 3);
  IntegratedDraws with, without;
  for (int b = 0; b < 10; ++b) {
    const int k0 = 2 * b, k1 = k0 + 16;  // blocks from large early to small late half swings
    const double kc_b = fit_integrated(v, k0, k1).kc_V_per_dps;
    const double beta_b = fit_integrated(cubes, k0, k1).kc_V_per_dps;
    for (IntegratedDraws* d : {&with, &without}) {
      d->kc.push_back(kc_b);
      d->pot.push_back(1.0);
      d->residual.push_back(0.01 * b);  // no tie between the residual's draws and c_u's
      d->cubic.push_back(0.0);
    }
    with.beta_dps2.push_back(beta_b);
  }
  integrated_with_bend(&bend, kc_int, with);
  integrated_with_bend(&bend, kc_int, without);
  double spread_with = 0.0, spread_without = 0.0;
  for (int b = 0; b < 10; ++b) {
    EXPECT_NEAR(with.kc[b], kc, 1e-12 * kc) << b;
    spread_with = std::max(spread_with, std::abs(with.kc[b] - kc));
    spread_without = std::max(spread_without, std::abs(without.kc[b] - kc));
  }
  EXPECT_GT(spread_without, 2e-4 * kc);  // the bend's scatter: 0.056 % of Kc at most here
  EXPECT_LT(spread_with, 1e-6 * spread_without);
}

TEST(HalfSwingBootstrap, WithoutABendEachReplicateIsItsKcTimesItsPotFactor) {
  IntegratedDraws d;
  d.kc = {1.0, 2.0};
  d.pot = {1.01, 0.99};
  integrated_with_bend(nullptr, 1.5, d);
  EXPECT_DOUBLE_EQ(d.kc[0], 1.01);
  EXPECT_DOUBLE_EQ(d.kc[1], 1.98);
}

}  // namespace
}  // namespace gyrorig::calib
