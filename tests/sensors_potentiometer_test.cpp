// The potentiometer and op-amp stage: ideal transfer, the linearity shape's definition, the
// op-amp's gain, offset and rails, the end stops, and the output noise level.
#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::sensors {
namespace {

constexpr double kD = core::kPi / 180.0;

TEST(Potentiometer, IdealTransferIsTheStraightLine) {
  const Potentiometer p(PotentiometerSpec{}, OpAmpSpec{}, 2000.0);
  // Defaults: no errors; 3.3 V over 300 deg at gain 3 about 1.65 V: 0.033 V/deg.
  for (double deg : {-40.0, -7.5, 0.0, 12.0, 40.0}) {
    EXPECT_NEAR(p.ideal_V(deg * kD), 1.65 + 0.033 * deg, 1e-12) << deg;
    EXPECT_NEAR(p.static_V(deg * kD), p.ideal_V(deg * kD), 1e-12) << deg;
  }
}

TEST(Potentiometer, LinearityErrorIsTheLegendreShapeClampedToTheTrack) {
  PotentiometerSpec spec;
  spec.linearity_pct = 1.5;
  const Potentiometer p(spec, OpAmpSpec{}, 2000.0);
  // Over the track, away from the clamped ends (the last 0.015 / 0.59 of x = +-1), the
  // deviation from the nominal line is exactly L P3(x).
  for (double deg = -145.0; deg <= 145.0; deg += 2.5) {
    const double x = deg / 150.0;
    const double err = p.wiper_fraction(deg * kD) - (0.5 + 0.5 * x);
    EXPECT_NEAR(err, 0.015 * 0.5 * x * (5 * x * x - 3), 1e-15) << deg;
  }
  // P3 has no straight-line part over [-1, 1]: its least-squares line is zero, so the best
  // line of the unclamped track is the nominal one (checked by quadrature of the shape).
  double sxg = 0.0, sg = 0.0;
  for (int i = 0; i < 2001; ++i) {
    const double x = -1.0 + i / 1000.0, g = 0.5 * x * (5 * x * x - 3);
    const double w = (i == 0 || i == 2000) ? 0.5 : 1.0;  // trapezoid rule
    sxg += w * x * g;
    sg += w * g;
  }
  EXPECT_NEAR(sxg / 1000.0, 0.0, 1e-5);
  EXPECT_NEAR(sg / 1000.0, 0.0, 1e-12);
  // Near mid-travel the slope changes by -3 L: 4.5 % for L = 1.5 %.
  const double local = (p.wiper_fraction(0.01 * kD) - p.wiper_fraction(-0.01 * kD)) / 0.02;
  EXPECT_NEAR(local * 300.0, 1.0 - 3 * 0.015, 1e-9);
  // The track's ends are exact: 0 and the supply, and the end stop beyond them.
  EXPECT_DOUBLE_EQ(p.wiper_fraction(150.0 * kD), 1.0);
  EXPECT_DOUBLE_EQ(p.wiper_fraction(149.0 * kD), 1.0);  // clamped: 1 - 1/300 + 0.015 * 0.96
  EXPECT_DOUBLE_EQ(p.wiper_fraction(-150.0 * kD), 0.0);
  EXPECT_DOUBLE_EQ(p.wiper_fraction(170.0 * kD), 1.0);
}

TEST(Potentiometer, OpAmpOffsetSeesTheNoiseGainAndRailsClip) {
  PotentiometerSpec pot;
  pot.mounting_offset_deg = 2.0;
  OpAmpSpec amp;
  amp.gain = 2.9;
  amp.input_offset_V = 0.001;
  amp.rail_low_V = 0.05;
  amp.rail_high_V = 3.25;
  const Potentiometer p(pot, amp, 2000.0);
  const double deg = 10.0;
  const double want = 1.65 + 2.9 * (3.3 * (0.5 + (deg + 2.0) / 300.0) - 1.65) + 3.9 * 0.001;
  EXPECT_NEAR(p.static_V(deg * kD), want, 1e-12);
  EXPECT_DOUBLE_EQ(p.static_V(80.0 * kD), 3.25);
  EXPECT_DOUBLE_EQ(p.static_V(-80.0 * kD), 0.05);
}

TEST(Potentiometer, NoiseLevelAtTheOutput) {
  PotentiometerSpec pot;
  pot.wiper_noise_V_per_rtHz = 3e-6;
  OpAmpSpec amp;
  amp.input_noise_V_per_rtHz = 1e-6;
  const double fs = 2000.0;
  const Potentiometer p(pot, amp, fs);
  const AnalogOutput out = p.measure(Eigen::VectorXd::Zero(200000), 1);
  const double var = (out.V.array() - out.V.mean()).square().mean();
  // Unfiltered: (G^2 Nw^2 + (1 + G)^2 Ni^2) fs; a variance from 2e5 samples to 0.3 %.
  const double want = (9.0 * 9e-12 + 16.0 * 1e-12) * fs;
  EXPECT_NEAR(var / want, 1.0, 5 * std::sqrt(2.0 / 200000));
  EXPECT_NEAR(out.V.mean(), 1.65, 1e-4);
}

TEST(Potentiometer, RejectsBadParameters) {
  PotentiometerSpec pot;
  pot.wiper_noise_V_per_rtHz = -1e-6;
  EXPECT_THROW(Potentiometer(pot, OpAmpSpec{}, 2000.0), core::InputError);
  pot = PotentiometerSpec{};
  pot.linearity_pct = 5.0;  // the track would not be monotonic
  EXPECT_THROW(Potentiometer(pot, OpAmpSpec{}, 2000.0), core::InputError);
  OpAmpSpec amp;
  amp.lpf = {1, 1200.0};
  EXPECT_THROW(Potentiometer(PotentiometerSpec{}, amp, 2000.0), core::InputError);
}

}  // namespace
}  // namespace gyrorig::sensors
