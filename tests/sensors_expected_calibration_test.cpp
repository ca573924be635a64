// What a perfect calibration would find, against independent computations: the pot's static
// line by Eigen's QR over the same table, and the gyro's pivot scale and rest output from the
// as-built parameters term by term.
#include "gyrorig/sensors/expected_calibration.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>

#include "gyrorig/sensors/presets.hpp"
#include "support/sensors_fixtures.hpp"

namespace gyrorig::sensors {
namespace {

TEST(ExpectedPotStatic, IsTheLeastSquaresLineOfTheNoiseFreeTable) {
  SuiteSpec s = make_ideal(paper_suite("idg300"));
  s.potentiometer.linearity_pct = 1.5;  // a bend, so the line's slope is not the slope at 0
  s.potentiometer.mounting_offset_deg = 7.0;
  const Potentiometer pot(s.potentiometer, s.opamp, 2000.0);
  const PotStaticExpectation e = expected_pot_static(pot, s.pot_static);
  ASSERT_EQ(e.angles_deg.size(), 9u);  // -40 to 40 deg in 10 deg steps
  Eigen::MatrixXd A(9, 2);
  Eigen::VectorXd y(9);
  for (int i = 0; i < 9; ++i) {
    A(i, 0) = 1.0;
    A(i, 1) = e.angles_deg[static_cast<std::size_t>(i)];
    y(i) = pot.static_V(A(i, 1) * core::kRadPerDeg);
    EXPECT_EQ(e.V[static_cast<std::size_t>(i)], y(i));
  }
  const Eigen::Vector2d c = A.colPivHouseholderQr().solve(y);
  EXPECT_NEAR(e.fit_slope_V_per_deg, c(1), 1e-14);
  EXPECT_NEAR(e.fit_intercept_V, c(0), 1e-13);
  EXPECT_EQ(e.V_at_zero, pot.static_V(0.0));
  // The bend makes the slope at zero differ from the line's (3 L at mid-travel, in % of the
  // supply over the travel): the two are computed apart, not one from the other.
  EXPECT_GT(std::abs(e.slope_V_per_deg_at_zero - e.fit_slope_V_per_deg), 1e-6);
}

TEST(ExpectedGyroCalibration, ScaleAlongThePivotAndTheRestOutputTermByTerm) {
  BoardSpec b = make_ideal(paper_suite("idg300")).board;
  GyroAxisSpec& y = b.gyro.axes[1];
  y.bias_tc_dps_per_C = 0.05;
  b.temperature_C = 31.0;  // 6 degC above the reference, a 1 degC/s ramp over a 2 s hold
  b.temperature_ramp_C_per_s = 1.0;
  const MotionTruth m = testing::static_motion(1000.0, 2.0, {0.0, 0.0, 0.0});
  const Eigen::Vector3d pivot = Eigen::Vector3d(0.0, 0.6, 0.8);  // a tilted pivot, unit
  const GyroExpectation e = expected_gyro_calibration(b, 1, m, pivot, 0.3);
  // The ideal y output senses the chip's y axis exactly.
  EXPECT_NEAR(e.pivot_scale_V_per_dps, y.scale_V_per_dps * 0.6, 1e-15);
  // The hold's last sample is at 1.999 s: its mean temperature is 6 + 0.5 * 1.999 degC above
  // the reference.
  const double want = y.zero_rate_V + y.scale_V_per_dps * (0.3 + 0.05 * (6.0 + 0.5 * 1.999));
  EXPECT_NEAR(e.rest_zero_rate_V, want, 1e-12);
}

// A warming board whose scale drifts with temperature: the label is the slope a least-squares
// line through the gyro's own noise-free output over the swing has (through its zero-rate
// output), computed here from the measured samples, not from the label's formula; the
// reference temperature's scale stays beside it.
TEST(ExpectedGyroCalibration, TheScaleIsTheSwingsAtItsTemperature) {
  BoardSpec b = make_ideal(paper_suite("idg300")).board;
  GyroAxisSpec& y = b.gyro.axes[1];
  y.scale_tc_pct_per_C = 0.5;
  b.temperature_C = 20.0;  // 5 degC below the reference, warming 0.4 degC/s over the record
  b.temperature_ramp_C_per_s = 0.4;
  const MotionTruth m = testing::swing_motion(testing::Swing{});
  const Eigen::Vector3d pivot(0.0, 1.0, 0.0);
  const GyroExpectation e = expected_gyro_calibration(b, 1, m, pivot, 0.0);
  const RateGyro g(b, 1, m.rate_Hz);
  const Eigen::VectorXd V = g.measure(m, 7).V, w = g.sensed_rate_dps(m);
  double sxy = 0.0, sxx = 0.0;
  for (Eigen::Index k = 4000; k < V.size(); ++k) {  // after the release at 2 s, 2000 Hz
    sxy += w[k] * (V[k] - y.zero_rate_V);
    sxx += w[k] * w[k];
  }
  EXPECT_NEAR(e.pivot_scale_V_per_dps / (sxy / sxx), 1.0, 1e-12);
  EXPECT_EQ(e.pivot_scale_at_reference_V_per_dps, y.scale_V_per_dps);
  // The swing decays, so its weight sits early: between the release's 20.8 degC and the
  // record's mean after it, 22.8 degC.
  EXPECT_GT(e.swing_temperature_C, 20.8);
  EXPECT_LT(e.swing_temperature_C, 22.8);
  // 0.5 %/degC a few degC below the reference: the two labels differ by percent.
  EXPECT_LT(e.pivot_scale_V_per_dps / e.pivot_scale_at_reference_V_per_dps, 0.99);
}

// A board at a constant temperature has the scale at that temperature, whatever the motion.
TEST(ExpectedGyroCalibration, AConstantTemperatureScalesTheLabelByItsCoefficient) {
  BoardSpec b = make_ideal(paper_suite("idg300")).board;
  b.gyro.axes[1].scale_tc_pct_per_C = 0.03;
  b.temperature_C = b.reference_temperature_C - 1.0;  // the paper scenes' 24 degC
  const MotionTruth m = testing::swing_motion(testing::Swing{});
  const GyroExpectation e = expected_gyro_calibration(b, 1, m, Eigen::Vector3d(0, 1, 0), 0.0);
  EXPECT_NEAR(e.swing_temperature_C, b.temperature_C, 1e-12);
  EXPECT_NEAR(e.pivot_scale_V_per_dps, b.gyro.axes[1].scale_V_per_dps * (1.0 - 0.0003), 1e-15);
}

}  // namespace
}  // namespace gyrorig::sensors
