#pragma once
// The unit of a gyro's output in calibration.json. An analog gyro's is V, and its keys say so
// (scale_V_per_dps, zero_bias_V); a digital gyro's is its own deg/s, so the same keys say dps
// (scale_dps_per_dps, zero_bias_dps): a name never carries a unit its number does not have.
#include <nlohmann/json.hpp>
#include <string>

namespace gyrorig::io {

// "V" or "dps".
inline constexpr const char* kOutputUnitKey = "output_unit";

// The key of a V-named quantity in `unit`: every "_"-separated V token becomes the unit's
// (V -> dps, V2 -> dps2, Vs -> deg: volt-seconds are degrees for a digital gyro). For "V"
// the key itself.
std::string key_in_unit(const std::string& key_V, const std::string& unit);

// Every key under `j` (objects and arrays, at any depth) in `unit`, and every budget line's
// "unit": "V" with it.
void rename_into_unit(nlohmann::json& j, const std::string& unit);

// A calibration.json's output unit: its "output_unit", "V" when absent (an analog gyro's).
std::string output_unit_of(const nlohmann::json& calibration);

}  // namespace gyrorig::io
