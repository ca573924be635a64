// The encoder as a second reference of exact scale beside the pot, and both at once: the
// synthetic swing with 10000 counts per revolution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calib_synthetic.hpp"
#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

bool covers(const Estimate& e, double truth) { return truth >= e.ci95_lo && truth <= e.ci95_hi; }

// The synthetic swing with an encoder of 10000 counts per revolution beside the pot: every
// gyro is calibrated against it too, with no pot slope uncertainty, and its count steps
// (0.036 deg, rms 0.0104 deg) are a finer reference than the pot's 0.4 mV of noise.
EncoderCounts encoder_of(const test::Synthetic& syn) {
  EncoderCounts enc;
  enc.counts_per_rev = 10000;
  enc.counts = (syn.theta_deg.array() / 0.036).floor().matrix();
  return enc;
}

TEST(Calibrate, AnEncoderIsASecondReferenceOfExactScale) {
  const test::SyntheticSpec spec;
  auto syn = test::make_synthetic(spec, 3);
  EncoderCounts enc = encoder_of(syn);
  syn.input.encoder = enc;
  const CalibrationResult r = calibrate(syn.input, CalibrationOptions{});
  ASSERT_TRUE(r.encoder.has_value());
  EXPECT_EQ(r.encoder->counts_per_rev, 10000);
  EXPECT_DOUBLE_EQ(r.encoder->count_step_deg, 0.036);
  ASSERT_EQ(r.encoder->gyros.size(), 1u);
  const GyroCalibration& by_pot = r.gyros[0];
  const GyroCalibration& by_encoder = r.encoder->gyros[0];
  EXPECT_EQ(by_encoder.pot_slope_rel_std_swing, 0.0);
  EXPECT_GT(by_pot.pot_slope_rel_std_swing, 0.0);
  EXPECT_TRUE(covers(by_encoder.least_squares, spec.gyros[0].kc_V_per_dps));
  EXPECT_LT(by_encoder.least_squares.std_error, by_pot.least_squares.std_error);
  EXPECT_NEAR(r.encoder->pendulum.omega_n_rad_s, spec.omega_n_rad_s, 0.01);
  // A stated eccentricity of 20 arcsec is a scale uncertainty of 20 / sqrt(2) arcsec in rad
  // (the arcsine's sd over an unknown phase), carried by every method's interval; the same
  // seeds, so the swing's own part is as before.
  syn.input.encoder->eccentricity_arcsec = 20.0;
  const GyroCalibration ecc = calibrate(syn.input, CalibrationOptions{}).encoder->gyros[0];
  const double u_ecc = 20.0 * std::numbers::pi / (180.0 * 3600.0) / std::sqrt(2.0);
  EXPECT_NEAR(ecc.pot_slope_rel_std_swing, u_ecc, 1e-12);
  EXPECT_EQ(ecc.least_squares.value, by_encoder.least_squares.value);
  const double se = by_encoder.least_squares.std_error / by_encoder.least_squares.value;
  EXPECT_NEAR(ecc.least_squares.std_error / ecc.least_squares.value, std::hypot(se, u_ecc),
              0.15 * u_ecc);
  syn.input.encoder->eccentricity_arcsec.reset();
  // Without the encoder there is no second reference.
  syn.input.encoder.reset();
  EXPECT_FALSE(calibrate(syn.input, CalibrationOptions{}).encoder.has_value());
  // Counts of another length than the time are refused.
  enc.counts.conservativeResize(enc.counts.size() - 1);
  syn.input.encoder = enc;
  EXPECT_THROW(calibrate(syn.input, CalibrationOptions{}), core::InputError);
}

TEST(Calibrate, EveryReferenceAtOnceWeighsThePotAndTheEncoderAndFlagsADisagreement) {
  const test::SyntheticSpec spec;
  auto syn = test::make_synthetic(spec, 3);
  syn.input.encoder = encoder_of(syn);
  const CalibrationResult r = calibrate(syn.input, CalibrationOptions{});
  ASSERT_EQ(r.combined.size(), 1u);
  const CombinedScale& c = r.combined[0];
  ASSERT_TRUE(c.absent_reason.empty()) << c.absent_reason;
  // Its inputs are each reference's least-squares Kc, split from that reference's budget.
  ASSERT_EQ(c.references.size(), 2u);
  EXPECT_EQ(c.references[0].reference, "potentiometer");
  EXPECT_EQ(c.references[0].kc_V_per_dps, r.gyros[0].least_squares.value);
  EXPECT_EQ(c.references[1].kc_V_per_dps, r.encoder->gyros[0].least_squares.value);
  // The GLS mean is never less certain than the better reference alone (its weights (0, 1) are
  // one of those it chose among), and here the encoder, far the better, carries most weight.
  EXPECT_LE(c.kc_V_per_dps.std_error, r.encoder->gyros[0].uncertainty_budget.combined_V_per_dps);
  EXPECT_GT(c.weights[1], 0.8);
  EXPECT_TRUE(covers(c.kc_V_per_dps, spec.gyros[0].kc_V_per_dps));
  EXPECT_TRUE(c.consistent);
  // A protractor whose marks read 1 % more than the angle: the pot reads every swing 1 % large
  // and its Kc is 1 % low, far beyond the two references' uncertainties, so the pair is flagged.
  for (double& a : syn.input.pot_static->angle_deg) a *= 1.01;
  const CalibrationResult bad = calibrate(syn.input, CalibrationOptions{});
  ASSERT_EQ(bad.combined.size(), 1u);
  EXPECT_NEAR(bad.combined[0].agreement[0].difference_V_per_dps / spec.gyros[0].kc_V_per_dps, -0.01,
              0.002);
  EXPECT_TRUE(bad.combined[0].agreement[0].disagree);
  EXPECT_FALSE(bad.combined[0].consistent);
  // An encoder wired to count the other way: its Kc comes out negative, and the two are
  // reported, not combined, and the calibration stands.
  syn.input.encoder->counts = -syn.input.encoder->counts;
  const CalibrationResult reversed = calibrate(syn.input, CalibrationOptions{});
  EXPECT_LT(reversed.encoder->gyros[0].least_squares.value, 0.0);
  ASSERT_EQ(reversed.combined.size(), 1u);
  EXPECT_NE(reversed.combined[0].absent_reason.find("has the other sign"), std::string::npos);
  // No encoder, nothing to combine.
  syn.input.encoder.reset();
  EXPECT_TRUE(calibrate(syn.input, CalibrationOptions{}).combined.empty());
}

}  // namespace
}  // namespace gyrorig::calib
