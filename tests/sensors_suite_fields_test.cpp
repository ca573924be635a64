// validate_bounds() takes its per-field checks from the field lists (suite_fields.hpp): ranges,
// non-zero sensitivities, and limits that infinity switches off.
#include "gyrorig/sensors/suite_fields.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::sensors {
namespace {

std::string error_of(const SuiteSpec& s) {
  try {
    validate_bounds(s);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Bad {
  void (*change)(SuiteSpec&);
  const char* message;
};

TEST(SuiteFields, RangesAndNonZeroOfTheListAreChecked) {
  const Bad cases[] = {
      {[](SuiteSpec& s) { s.potentiometer.electrical_travel_deg = 361.0; },
       "potentiometer.electrical_travel_deg: must be at most 360, got 361"},
      {[](SuiteSpec& s) { s.opamp.gain = 0.0; }, "opamp.gain: must be above 0, got 0"},
      {[](SuiteSpec& s) { s.logger.clock_drift_ppm = 2e4; },
       "logger.clock_drift_ppm: must be between -10000 and 10000, got 20000"},
      {[](SuiteSpec& s) { s.board.gyro.misalignment_deg[2] = std::nan(""); },
       "board.gyro.misalignment_deg: must be a finite number, got nan"},
      {[](SuiteSpec& s) { s.board.accel.axes[2].scale_V_per_g = 0.0; },
       "board.accel.axes.z.scale_V_per_g: must not be 0"},
      {[](SuiteSpec& s) { s.potentiometer.supply_V = kInf; },
       "potentiometer.supply_V: must be a finite number, got inf"},
      {[](SuiteSpec& s) { s.opamp.rail_high_V = std::nan(""); },
       "opamp.rail_high_V: must be a number, got NaN"},
  };
  for (const Bad& c : cases) {
    SuiteSpec s = paper_suite();
    c.change(s);
    EXPECT_EQ(error_of(s), c.message);
  }
}

// A scene file's plausibility bounds (a 30 V pot supply, a +-10 V logger) do not bind code.
TEST(SuiteFields, OnlyHardRangesBindStructsBuiltInCode) {
  SuiteSpec s = paper_suite();
  s.potentiometer.supply_V = 31.0;
  s.logger.vref_V = 20.0;
  s.logger.input_max_V = 20.0;
  s.board.temperature_C = 200.0;
  EXPECT_EQ(error_of(s), "");
}

TEST(SuiteFields, InfinitySwitchesLimitsOffOnlyOnTheirOpenSide) {
  SuiteSpec s = paper_suite();
  s.opamp.rail_low_V = -kInf;
  s.opamp.rail_high_V = kInf;
  s.board.gyro.axes[0].saturation_dps = kInf;
  EXPECT_EQ(error_of(s), "");
  s.board.gyro.axes[0].saturation_dps = -kInf;
  EXPECT_EQ(error_of(s), "board.gyro.axes.x.saturation_dps: must be above 0, got -inf");
}

TEST(SuiteFields, TheIdealSuitePassesItsOwnChecks) {
  for (const char* board : {"idg300", "idg500"}) {
    EXPECT_EQ(error_of(make_ideal(paper_suite(board))), "") << board;
  }
}

}  // namespace
}  // namespace gyrorig::sensors
