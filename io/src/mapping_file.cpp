#include "gyrorig/io/mapping_file.hpp"

#include <algorithm>
#include <charconv>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/io/csv.hpp"
#include "json_read.hpp"
#include "mapping_rate_table.hpp"

namespace gyrorig::io {

using core::InputError;
using namespace detail;
using nlohmann::json;
namespace fs = std::filesystem;

calib::TimeWindow parse_time_window(const std::string& text) {
  const auto colon = text.find(':');
  double a = 0, b = 0;
  bool ok = colon != std::string::npos;
  if (ok) {
    const std::string_view s1(text.data(), colon),
        s2(text.data() + colon + 1, text.size() - colon - 1);
    const auto r1 = std::from_chars(s1.data(), s1.data() + s1.size(), a);
    const auto r2 = std::from_chars(s2.data(), s2.data() + s2.size(), b);
    ok = r1.ec == std::errc() && r1.ptr == s1.data() + s1.size() && r2.ec == std::errc() &&
         r2.ptr == s2.data() + s2.size() && b > a;
  }
  if (ok)
    ok = domain_problem(a, domain::kTimeS).empty() && domain_problem(b, domain::kTimeS).empty();
  if (!ok)
    throw InputError("--rest " + core::excerpt(text) +
                     ": give START:END in seconds, START < END, e.g. 0:4.9");
  return {a, b, "given"};
}

namespace {

void check_choice(const std::optional<std::string>& v, const std::vector<std::string>& allowed,
                  const std::string& where) {
  if (!v || std::find(allowed.begin(), allowed.end(), *v) != allowed.end()) return;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw InputError(where + ": " + core::excerpt(*v) + " is not one of " + list);
}

// A column by its header's name, or by its 1-based position (a whole number, stored as "#N",
// which is how the CSV reader is asked for a position).
std::optional<std::string> opt_column(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_number()) return opt_string(j, key, where);
  // Appended, not "#" + to_string(): GCC 12 warns of a memcpy overlap that cannot happen.
  std::string column = "#";
  column += std::to_string(*opt_int(j, key, where, domain::kColumnPosition));
  return column;
}

std::vector<GyroColumn> read_gyro_columns(const json& list, const std::string& w) {
  if (!list.is_array()) throw InputError(w + ": must be a list");
  std::vector<GyroColumn> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& g = list[i];
    const std::string gw = w + "[" + std::to_string(i) + "]";
    check_keys(g,
               {"name", "column", "part", "nominal_scale_V_per_dps", "scale_tolerance_pct",
                "nominal_zero_rate_V", "full_scale_dps"},
               gw);
    GyroColumn c;
    c.column = opt_column(g, "column", gw).value_or("");
    if (c.column.empty()) throw InputError(gw + ": needs a column");
    // A position is no name: calibration.json and the figures would be keyed "#3".
    if (column_position(c.column) && !g.contains("name")) {
      throw InputError(gw + ": a gyro given by its column's position needs a name");
    }
    c.name = opt_string(g, "name", gw).value_or(c.column);
    c.part = opt_string(g, "part", gw);
    c.nominal_scale_V_per_dps =
        opt_number(g, "nominal_scale_V_per_dps", gw, domain::kNominalScaleVPerDps);
    c.scale_tolerance_pct = opt_number(g, "scale_tolerance_pct", gw, domain::kScaleTolerancePct);
    c.nominal_zero_rate_V = opt_number(g, "nominal_zero_rate_V", gw, domain::kNominalZeroRateV);
    c.full_scale_dps = opt_number(g, "full_scale_dps", gw, domain::kFullScaleDps);
    out.push_back(c);
  }
  return out;
}

// "format" and "time": how the file's fields are split and what its time column counts.
void read_layout(const json& j, const std::string& w, InputMapping& m) {
  if (j.contains("format")) {
    check_keys(j["format"], {"delimiter", "header"}, w + ".format");
    m.delimiter = opt_string(j["format"], "delimiter", w + ".format");
    check_choice(m.delimiter, kDelimiters, w + ".format.delimiter");
    m.header = opt_bool(j["format"], "header", w + ".format");
  }
  if (j.contains("time")) {
    check_keys(j["time"], {"column", "unit", "tick_s", "sample_rate_Hz"}, w + ".time");
    if (j["time"].contains("column") && j["time"]["column"].is_null()) {
      m.time_column = "";
    } else {
      m.time_column = opt_column(j["time"], "column", w + ".time");
    }
    m.time_unit = opt_string(j["time"], "unit", w + ".time");
    check_choice(m.time_unit, kTimeUnits, w + ".time.unit");
    m.tick_s = opt_number(j["time"], "tick_s", w + ".time", domain::kTickS);
    m.sample_rate_Hz = opt_number(j["time"], "sample_rate_Hz", w + ".time", domain::kSampleRateHz);
  }
}

}  // namespace

InputMapping read_mapping_file(const fs::path& file) {
  const std::string text = read_text(file, "check the path");
  const json j = parse_json_text(text, file);
  const std::string w = file.string();
  check_keys(j,
             {"recording", "metadata", "pot_static", "format", "time", "pot", "units", "adc",
              "gyros", "rest_periods", "release_t_s", "pot_calibration", "datasheet", "rate_table"},
             w);
  const fs::path base = file.parent_path();
  auto rel = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? fs::path(p) : base / p;
  };
  InputMapping m;
  try {
    if (const auto r = opt_string(j, "recording", w)) m.recording_csv = rel(*r);
    if (j.contains("metadata")) {
      if (j["metadata"].is_null()) {
        m.no_recording_json = true;
      } else {
        m.recording_json = rel(opt_string(j, "metadata", w).value());
      }
    }
    if (const auto p = opt_string(j, "pot_static", w)) m.pot_static_csv = rel(*p);
    read_layout(j, w, m);
    if (j.contains("pot")) {
      check_keys(j["pot"], {"column", "units"}, w + ".pot");
      m.pot_column = opt_column(j["pot"], "column", w + ".pot");
      m.pot_units = opt_string(j["pot"], "units", w + ".pot");
      check_choice(m.pot_units, kPotUnits, w + ".pot.units");
    }
    m.units = opt_string(j, "units", w);
    check_choice(m.units, kValueUnits, w + ".units");
    if (j.contains("adc")) {
      check_keys(j["adc"], {"bits", "vref_V"}, w + ".adc");
      m.adc_bits = opt_int(j["adc"], "bits", w + ".adc", domain::kAdcBits);
      m.adc_vref_V = opt_number(j["adc"], "vref_V", w + ".adc", domain::kVrefV);
    }
    if (j.contains("gyros")) m.gyros = read_gyro_columns(j["gyros"], w + ".gyros");
    if (j.contains("rest_periods"))
      m.rest_periods = read_windows(j["rest_periods"], w + ".rest_periods");
    m.release_t_s = opt_number(j, "release_t_s", w, domain::kTimeS);
    if (j.contains("pot_calibration")) {
      check_keys(j["pot_calibration"], {"slope_V_per_deg", "offset_V"}, w + ".pot_calibration");
      const std::string pw = w + ".pot_calibration";
      m.pot_slope_V_per_deg =
          opt_number(j["pot_calibration"], "slope_V_per_deg", pw, domain::kPotSlopeVPerDeg);
      m.pot_offset_V = opt_number(j["pot_calibration"], "offset_V", pw, domain::kLoggerVoltageV);
    }
    if (j.contains("rate_table")) m.rate_table = read_rate_table_logs(j["rate_table"], file, text);
    if (j.contains("datasheet")) {
      const std::string dw = w + ".datasheet";
      check_keys(j["datasheet"],
                 {"part", "nominal_scale_V_per_dps", "scale_tolerance_pct", "nominal_zero_rate_V",
                  "lsb_dps"},
                 dw);
      m.part = opt_string(j["datasheet"], "part", dw);
      m.nominal_scale_V_per_dps =
          opt_number(j["datasheet"], "nominal_scale_V_per_dps", dw, domain::kNominalScaleVPerDps);
      m.scale_tolerance_pct =
          opt_number(j["datasheet"], "scale_tolerance_pct", dw, domain::kScaleTolerancePct);
      m.nominal_zero_rate_V =
          opt_number(j["datasheet"], "nominal_zero_rate_V", dw, domain::kNominalZeroRateV);
      m.gyro_lsb_dps = opt_number(j["datasheet"], "lsb_dps", dw, domain::kGyroLsbDps);
    }
  } catch (const json::exception& e) {
    throw InputError(w + ": " + e.what());
  }
  return m;
}

InputMapping merge_mappings(const InputMapping& base, const InputMapping& over) {
  InputMapping m = base;
  auto take = [](auto& dst, const auto& src) {
    if (src) dst = src;
  };
  take(m.recording_csv, over.recording_csv);
  take(m.recording_json, over.recording_json);
  m.no_recording_json = base.no_recording_json || over.no_recording_json;
  take(m.pot_static_csv, over.pot_static_csv);
  take(m.time_column, over.time_column);
  take(m.time_unit, over.time_unit);
  take(m.tick_s, over.tick_s);
  take(m.delimiter, over.delimiter);
  take(m.header, over.header);
  take(m.sample_rate_Hz, over.sample_rate_Hz);
  take(m.pot_column, over.pot_column);
  take(m.pot_units, over.pot_units);
  if (!over.gyros.empty()) m.gyros = over.gyros;
  take(m.units, over.units);
  take(m.adc_bits, over.adc_bits);
  take(m.adc_vref_V, over.adc_vref_V);
  take(m.rest_periods, over.rest_periods);
  take(m.release_t_s, over.release_t_s);
  take(m.pot_slope_V_per_deg, over.pot_slope_V_per_deg);
  take(m.pot_offset_V, over.pot_offset_V);
  take(m.part, over.part);
  take(m.nominal_scale_V_per_dps, over.nominal_scale_V_per_dps);
  take(m.scale_tolerance_pct, over.scale_tolerance_pct);
  take(m.nominal_zero_rate_V, over.nominal_zero_rate_V);
  take(m.gyro_lsb_dps, over.gyro_lsb_dps);
  take(m.rate_table, over.rate_table);
  return m;
}

}  // namespace gyrorig::io
