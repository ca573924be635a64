// io/output_unit.hpp: a digital gyro's calibration.json keys carry dps where an analog gyro's
// carry V, token by token, and nothing else moves.
#include "gyrorig/io/output_unit.hpp"

#include <gtest/gtest.h>

#include "gyrorig/core/error.hpp"

namespace gyrorig::io {
namespace {

using nlohmann::json;

TEST(OutputUnit, EveryVoltTokenOfAKeyBecomesTheUnitsAndNothingElse) {
  EXPECT_EQ(key_in_unit("scale_V_per_dps", "dps"), "scale_dps_per_dps");
  EXPECT_EQ(key_in_unit("zero_bias_V", "dps"), "zero_bias_dps");
  EXPECT_EQ(key_in_unit("cubic_V_per_dps3", "dps"), "cubic_dps_per_dps3");
  EXPECT_EQ(key_in_unit("noise_variance_ratio_V2_per_dps2", "dps"),
            "noise_variance_ratio_dps2_per_dps2");
  EXPECT_EQ(key_in_unit("integral_Vs", "dps"), "integral_deg");
  // Tokens that only hold a V, and keys without one, are left alone.
  EXPECT_EQ(key_in_unit("Vref_V_max", "dps"), "Vref_dps_max");
  EXPECT_EQ(key_in_unit("delay_s", "dps"), "delay_s");
  EXPECT_EQ(key_in_unit("scale_V_per_dps", "V"), "scale_V_per_dps");
  EXPECT_THROW(key_in_unit("scale_V_per_dps", "mV"), core::InputError);
}

TEST(OutputUnit, RenamesAtEveryDepthAndTheBudgetLinesUnit) {
  json j = {{"scale_V_per_dps", {{"least_squares", {{"value", 1.0}}}}},
            {"lines", json::array({{{"unit", "V"}, {"contribution_V_per_dps", 2.0}},
                                   {{"unit", "deg"}, {"contribution_V_per_dps", 3.0}}})},
            {"verdict", "V"}};
  rename_into_unit(j, "dps");
  EXPECT_EQ(j["scale_dps_per_dps"]["least_squares"]["value"], 1.0);
  EXPECT_EQ(j["lines"][0]["unit"], "deg/s");
  EXPECT_EQ(j["lines"][0]["contribution_dps_per_dps"], 2.0);
  EXPECT_EQ(j["lines"][1]["unit"], "deg");  // the reference's lines keep theirs
  EXPECT_EQ(j["verdict"], "V");             // only a line's unit is a unit
  EXPECT_FALSE(j.contains("scale_V_per_dps"));
  json same = {{"scale_V_per_dps", 1.0}};
  rename_into_unit(same, "V");
  EXPECT_TRUE(same.contains("scale_V_per_dps"));
  EXPECT_EQ(output_unit_of(json{{"output_unit", "dps"}}), "dps");
  EXPECT_EQ(output_unit_of(json::object()), "V");
}

}  // namespace
}  // namespace gyrorig::io
