#pragma once
// Reading JSON input with errors that name the file and key path (private to io/).
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/io/input_domains.hpp"

namespace gyrorig::io::detail {

// Throws InputError on a key of j not in `allowed` (a typo must not be ignored).
void check_keys(const nlohmann::json& j, const std::set<std::string>& allowed,
                const std::string& where);
std::optional<double> opt_number(const nlohmann::json& j, const char* key,
                                 const std::string& where);
// The same, refused unless it lies in `domain` (io/input_domains.hpp).
std::optional<double> opt_number(const nlohmann::json& j, const char* key, const std::string& where,
                                 const Domain& domain);
// A whole number in `domain`, e.g. the ADC's bits (12.5 was read as 12).
std::optional<int> opt_int(const nlohmann::json& j, const char* key, const std::string& where,
                           const Domain& domain);
std::optional<bool> opt_bool(const nlohmann::json& j, const char* key, const std::string& where);
// Whether v is a whole number an int holds: casting one that is not (1e300, NaN) to int is
// undefined behaviour, found in four readers while fuzzing them (docs/reliability.md).
inline bool is_int(double v) {
  return v >= static_cast<double>(std::numeric_limits<int>::min()) &&
         v <= static_cast<double>(std::numeric_limits<int>::max()) && v == std::floor(v);
}
std::optional<std::string> opt_string(const nlohmann::json& j, const char* key,
                                      const std::string& where);
// A list of {start_s, end_s, what}, each with start_s < end_s (times: domain::kTimeS).
std::vector<calib::TimeWindow> read_windows(const nlohmann::json& j, const std::string& where);
nlohmann::json parse_json_file(const std::filesystem::path& file);
// `text` read from `file` (named in the error).
nlohmann::json parse_json_text(const std::string& text, const std::filesystem::path& file);

// The 1-based line where the value at `key` starts in `text` (valid JSON, as parse_json_file
// read it), e.g. key "channels[2].name"; 0 if there is none. nlohmann keeps no positions, and
// a message must name the line. Iterative, O(depth) memory: a 1 MiB file nested 500 000 deep
// costs no stack.
int json_line_of(std::string_view text, const std::string& key);

}  // namespace gyrorig::io::detail
