// make_ideal() switches every error term off, validate() rejects each bad parameter with a
// message that names it, and the static-calibration angles are exact.
#include <gtest/gtest.h>

#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/sensors/suite_spec.hpp"

namespace gyrorig::sensors {
namespace {

std::string error_of(const SuiteSpec& s, double rate = 2000.0) {
  try {
    validate(s, rate);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SuiteSpec, MakeIdealSwitchesEveryErrorOff) {
  SuiteSpec s = paper_suite("idg500");
  s.potentiometer.mounting_offset_deg = 1.0;
  s.board.gyro.misalignment_deg = {1, 2, 3};
  const SuiteSpec i = make_ideal(s);
  EXPECT_EQ(i.potentiometer.linearity_pct, 0.0);
  EXPECT_EQ(i.potentiometer.mounting_offset_deg, 0.0);
  EXPECT_EQ(i.opamp.lpf.order, 0);
  EXPECT_EQ(i.board.gyro.misalignment_deg, (std::array<double, 3>{0, 0, 0}));
  for (const auto& a : i.board.gyro.axes) {
    EXPECT_EQ(a.noise_density_dps_per_rtHz, 0.0);
    EXPECT_EQ(a.bias_instability_dps, 0.0);
    EXPECT_EQ(a.nonlinearity_pct_fs, 0.0);
    EXPECT_EQ(a.lpf.order, 0);
    EXPECT_EQ(a.cross_axis_pct, (std::array<double, 3>{0, 0, 0}));
    EXPECT_EQ(a.g_sensitivity_dps_per_g, (std::array<double, 3>{0, 0, 0}));
    // The transfer the calibration must find stays.
    EXPECT_EQ(a.scale_V_per_dps, a.nominal_scale_V_per_dps);
  }
  EXPECT_EQ(i.logger.channel_skew_s, 0.0);
  EXPECT_EQ(i.logger.clock_drift_ppm, 0.0);
  EXPECT_EQ(i.logger.adc_bits, s.logger.adc_bits);
  EXPECT_EQ(error_of(i), "");
}

TEST(SuiteSpec, RejectsTheIssuesBadParameters) {
  SuiteSpec s = paper_suite();
  s.board.gyro.axes[0].noise_density_dps_per_rtHz = -0.5;
  EXPECT_EQ(error_of(s),
            "board.gyro.axes.x.noise_density_dps_per_rtHz: must be at least 0, got -0.5");
  s = paper_suite();
  s.board.gyro.axes[1].lpf.corner_Hz = 1200.0;
  EXPECT_EQ(error_of(s),
            "board.gyro.axes.y.lpf.corner_Hz: 1200 Hz is at or above the Nyquist frequency 1000 "
            "Hz of the internal rate 2000 Hz");
  s = paper_suite();
  s.board.accel.axes[2].lpf.corner_Hz = 700.0;
  EXPECT_EQ(error_of(s, 1000.0).rfind("board.accel.axes.z.lpf.corner_Hz: 700 Hz", 0), 0u);
  s = paper_suite();
  s.logger.sample_rate_Hz = 0.0;
  EXPECT_EQ(error_of(s), "logger.sample_rate_Hz: must be above 0, got 0");
  s = paper_suite();
  s.logger.adc_bits = 25;
  EXPECT_EQ(error_of(s), "logger.adc_bits: must be between 1 and 24, got 25");
  s = paper_suite();
  s.potentiometer.wiper_noise_V_per_rtHz = -1e-6;
  EXPECT_EQ(error_of(s), "potentiometer.wiper_noise_V_per_rtHz: must be at least 0, got -1e-06");
  s = paper_suite();
  s.board.gyro.axes[1].output = "x";
  EXPECT_EQ(error_of(s), "board.gyro.axes.x.output: two gyro outputs are named 'x'");
  s = paper_suite();
  s.pot_static.trials = 0;
  EXPECT_EQ(error_of(s), "pot_static.trials: must be between 1 and 1000, got 0");
  EXPECT_EQ(error_of(paper_suite(), 0.0), "internal rate: must be above 0 Hz, got 0");
}

TEST(SuiteSpec, StaticCalibrationAngles) {
  const auto a = pot_static_angles_deg(paper_pot_static());
  ASSERT_EQ(a.size(), 9u);
  EXPECT_EQ(a.front(), -40.0);
  EXPECT_EQ(a[4], 0.0);
  EXPECT_EQ(a.back(), 40.0);
  PotStaticSpec one;
  one.angle_min_deg = one.angle_max_deg = 5.0;
  EXPECT_EQ(pot_static_angles_deg(one), std::vector<double>{5.0});
}

}  // namespace
}  // namespace gyrorig::sensors
