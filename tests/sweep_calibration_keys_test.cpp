// The calibration options a sweep varies (sweep/src/calibration_keys.cpp).
#include "gyrorig/sweep/calibration_keys.hpp"

#include <gtest/gtest.h>

#include "gyrorig/core/error.hpp"

namespace gyrorig::sweep {
namespace {

TEST(CalibrationKeys, EachOptionLandsInItsField) {
  calib::CalibrationOptions o;
  set_calibration_option(o, "cutoff_Hz", "3.5");
  set_calibration_option(o, "stop_Hz", "9");
  set_calibration_option(o, "attenuation_dB", "40");
  set_calibration_option(o, "min_rate_dps", "0");
  set_calibration_option(o, "pot_order", "3");
  set_calibration_option(o, "bootstrap_replicates", "50");
  set_calibration_option(o, "max_delay_s", "0.02");
  set_calibration_option(o, "compensate_delay", "false");
  set_calibration_option(o, "zero_rate_scale", "true");
  set_calibration_option(o, "clock_tolerance_ppm", "20");
  EXPECT_EQ(o.cutoff_Hz, 3.5);
  EXPECT_EQ(o.stop_Hz, 9.0);
  EXPECT_EQ(o.attenuation_dB, 40.0);
  EXPECT_EQ(o.min_rate_dps, 0.0);
  EXPECT_EQ(o.pot_order, 3);
  EXPECT_EQ(o.bootstrap_replicates, 50);
  EXPECT_EQ(o.max_delay_s, 0.02);
  EXPECT_FALSE(o.compensate_delay);
  EXPECT_TRUE(o.zero_rate_scale);
  EXPECT_EQ(o.clock_tolerance_ppm, 20.0);
  EXPECT_EQ(calibration_option_names().size(), 10u);
}

TEST(CalibrationKeys, OutOfRangeAndUnknownAreInputErrors) {
  calib::CalibrationOptions o;
  EXPECT_THROW(set_calibration_option(o, "cutoff_Hz", "0"), core::InputError);
  EXPECT_THROW(set_calibration_option(o, "cutoff_Hz", "fast"), core::InputError);
  EXPECT_THROW(set_calibration_option(o, "min_rate_dps", "-1"), core::InputError);
  EXPECT_THROW(set_calibration_option(o, "pot_order", "1.5"), core::InputError);
  EXPECT_THROW(set_calibration_option(o, "bootstrap_replicates", "-3"), core::InputError);
  EXPECT_THROW(set_calibration_option(o, "compensate_delay", "maybe"), core::InputError);
  EXPECT_THROW(set_calibration_option(o, "clock_tolerance_ppm", "-1"), core::InputError);
  EXPECT_THROW(set_calibration_option(o, "clock_tolerance_ppm", "nan"), core::InputError);
  EXPECT_THROW(set_calibration_option(o, "zero_rate_scale", "1.5"), core::InputError);
  EXPECT_THROW(set_calibration_option(o, "seed", "3"), core::InputError);
  EXPECT_EQ(o.cutoff_Hz, calib::CalibrationOptions{}.cutoff_Hz);  // untouched by a refusal
}

}  // namespace
}  // namespace gyrorig::sweep
