#include "gyrorig/io/output_unit.hpp"

#include <sstream>

#include "gyrorig/core/error.hpp"

namespace gyrorig::io {

using nlohmann::json;

namespace {

std::string token_in_unit(const std::string& token, const std::string& unit) {
  if (unit != "dps") return token;
  if (token == "V") return "dps";
  if (token == "V2") return "dps2";
  if (token == "Vs") return "deg";
  return token;
}

}  // namespace

std::string key_in_unit(const std::string& key_V, const std::string& unit) {
  if (unit == "V") return key_V;
  if (unit != "dps") throw core::InputError("output unit '" + unit + "': V or dps");
  std::string out, token;
  std::istringstream in(key_V);
  for (bool first = true; std::getline(in, token, '_'); first = false) {
    if (!first) out.push_back('_');
    out.append(token_in_unit(token, unit));
  }
  return out;
}

void rename_into_unit(json& j, const std::string& unit) {
  if (unit == "V") return;
  if (j.is_array()) {
    for (auto& e : j) rename_into_unit(e, unit);
    return;
  }
  if (!j.is_object()) return;
  json out = json::object();
  for (auto& [key, value] : j.items()) {
    rename_into_unit(value, unit);
    if (key == "unit" && value == "V") value = "deg/s";
    out[key_in_unit(key, unit)] = std::move(value);
  }
  j = std::move(out);
}

std::string output_unit_of(const json& calibration) {
  return calibration.is_object() ? calibration.value(kOutputUnitKey, std::string("V"))
                                 : std::string("V");
}

}  // namespace gyrorig::io
