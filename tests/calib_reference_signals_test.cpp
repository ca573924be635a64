#include "reference_signals.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "calib_steps.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

// Without noise the error is the ZPLP's pass-band ripple: a Kaiser design ripples as much in
// the pass band as it attenuates in the stop band, 10^(-60/20) = 1e-3 per pass, so at most
// 2e-3 of the 180 deg/s and 41 deg amplitudes after the forward and backward passes. The
// five-point difference adds (w h)^4 / 30 = 8e-9.
TEST(ReferenceSignals, AngleAndRateOfANoiselessSwing) {
  const auto spec = test::noiseless_spec();
  const auto syn = test::make_synthetic(spec, 1);
  const ReferenceSignals ref = reference_signals(syn.input, CalibrationOptions{}, spec.fs_Hz);
  EXPECT_EQ(ref.kernel_half, ref.zplp.taps - 1);
  EXPECT_LT((ref.angle_deg - syn.theta_deg).cwiseAbs().maxCoeff(), 1e-9);
  const Eigen::Index n = syn.theta_deg.size(), k = ref.kernel_half;
  // Away from the release, whose kink the filter smears, and from the ends.
  const auto first = static_cast<Eigen::Index>(6.0 * spec.fs_Hz);
  const Eigen::VectorXd err =
      ref.omega_dps.segment(first, n - k - first) - syn.omega_dps.segment(first, n - k - first);
  EXPECT_LT(err.cwiseAbs().maxCoeff(), 2e-3 * 180.0);
  EXPECT_LT((ref.angle_filtered_deg.segment(first, n - k - first) -
             syn.theta_deg.segment(first, n - k - first))
                .cwiseAbs()
                .maxCoeff(),
            2e-3 * 41.0);
}

TEST(ReferenceSignals, PotCalibrationNeedsATableOrALineAndAMovingPot) {
  auto syn = test::make_synthetic(test::SyntheticSpec{}, 1);
  const PotFit fit = pot_calibration(syn.input, CalibrationOptions{});
  EXPECT_TRUE(fit.from_table);
  EXPECT_NEAR(fit.slope_V_per_deg, 0.011, 1e-4);
  syn.input.pot_static.reset();
  EXPECT_THROW(pot_calibration(syn.input, {}), core::InputError);
  syn.input.pot_given = pot_fit_from_line(0.01, 1.6);
  EXPECT_EQ(pot_calibration(syn.input, {}).slope_V_per_deg, 0.01);
  syn.input.pot_V.setConstant(1.6);
  EXPECT_THROW(pot_calibration(syn.input, {}), core::InputError);
}

}  // namespace
}  // namespace gyrorig::calib
