#include "json_read.hpp"

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/io/csv.hpp"

namespace gyrorig::io::detail {

using core::InputError;
using nlohmann::json;
namespace fs = std::filesystem;

void check_keys(const json& j, const std::set<std::string>& allowed, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where + ": unknown key " + core::excerpt(key) + " (known: " + list + ")");
    }
  }
}

std::optional<double> opt_number(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  if (!j.at(key).is_number()) throw InputError(where + "." + key + ": must be a number");
  return j.at(key).get<double>();
}

std::optional<double> opt_number(const json& j, const char* key, const std::string& where,
                                 const Domain& domain) {
  const auto v = opt_number(j, key, where);
  if (v) checked(*v, domain, core::Where{"", 0, where + "." + key});
  return v;
}

std::optional<int> opt_int(const json& j, const char* key, const std::string& where,
                           const Domain& domain) {
  Domain whole = domain;
  whole.whole = true;
  const auto v = opt_number(j, key, where, whole);
  return v ? std::optional<int>(static_cast<int>(*v)) : std::nullopt;
}

std::optional<bool> opt_bool(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  if (!j.at(key).is_boolean()) throw InputError(where + "." + key + ": must be true or false");
  return j.at(key).get<bool>();
}

std::optional<std::string> opt_string(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  if (!j.at(key).is_string()) throw InputError(where + "." + key + ": must be a string");
  return j.at(key).get<std::string>();
}

std::vector<calib::TimeWindow> read_windows(const json& j, const std::string& where) {
  if (!j.is_array()) throw InputError(where + ": must be a list of {start_s, end_s}");
  std::vector<calib::TimeWindow> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string w = where + "[" + std::to_string(i) + "]";
    check_keys(j[i], {"start_s", "end_s", "what"}, w);
    const auto a = opt_number(j[i], "start_s", w, domain::kTimeS);
    const auto b = opt_number(j[i], "end_s", w, domain::kTimeS);
    if (!a || !b || !(*b > *a)) throw InputError(w + ": needs start_s < end_s");
    out.push_back({*a, *b, opt_string(j[i], "what", w).value_or("")});
  }
  return out;
}

json parse_json_file(const fs::path& file) {
  const std::string text = read_text(file, "check the path");
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    // Not only parse_error: a number past double (1e400) is out_of_range.406 (found by
    // fuzz_camera_json; it escaped as an internal error from every JSON reader).
    throw InputError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace gyrorig::io::detail
