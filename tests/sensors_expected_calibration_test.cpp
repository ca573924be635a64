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

}  // namespace
}  // namespace gyrorig::sensors
