#include "calib_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "commands.hpp"
#include "gyrorig/calib/calib_error.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string read_text(const fs::path& file, const std::string& what_to_do) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be read; " + what_to_do);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '"'))
    s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '"')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

// A comma-separated file with one header line; '#' lines and blank lines are skipped.
struct Csv {
  fs::path file;
  std::vector<std::string> header;
  std::vector<Eigen::VectorXd> columns;  // the requested ones, in request order
  std::vector<long> line;                // file line of each row (1-based)
};

// A request for one column: its name and what to tell the user if it is missing.
struct ColumnRequest {
  std::string name;
  std::string hint;
};

Csv read_csv(const fs::path& file, const std::vector<ColumnRequest>& wanted) {
  Csv csv;
  csv.file = file;
  const std::string text = read_text(file, "check the path");
  std::vector<int> index;
  std::vector<std::vector<double>> cols(wanted.size());
  long line_no = 0;
  std::size_t pos = 0;
  bool have_header = false;
  std::size_t fields = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line(text.data() + pos,
                                (nl == std::string::npos ? text.size() : nl) - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    ++line_no;
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const auto f = split(line);
    if (!have_header) {
      have_header = true;
      fields = f.size();
      for (auto h : f) csv.header.emplace_back(h);
      for (const auto& w : wanted) {
        const auto it = std::find(csv.header.begin(), csv.header.end(), w.name);
        if (it == csv.header.end()) {
          std::string names;
          for (const auto& h : csv.header) names += (names.empty() ? "" : ", ") + h;
          throw InputError(file.string() + ": no column '" + w.name +
                           "' (the header has: " + names + "); " + w.hint);
        }
        index.push_back(static_cast<int>(it - csv.header.begin()));
      }
      continue;
    }
    if (f.size() != fields) {
      throw InputError(file.string() + " line " + std::to_string(line_no) + ": " +
                       std::to_string(f.size()) + " fields where the header has " +
                       std::to_string(fields) + "; repair or delete the line");
    }
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      const std::string_view s = f[static_cast<std::size_t>(index[k])];
      double v = 0.0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) {
        throw InputError(file.string() + " line " + std::to_string(line_no) + ", column '" +
                         wanted[k].name + "': '" + std::string(s) +
                         "' is not a finite number; repair or delete the line");
      }
      cols[k].push_back(v);
    }
    csv.line.push_back(line_no);
  }
  if (!have_header) throw InputError(file.string() + ": empty file (no header line)");
  for (auto& c : cols) {
    csv.columns.push_back(
        Eigen::Map<Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(c.size())));
  }
  return csv;
}

// --- JSON helpers -----------------------------------------------------------------------

void check_keys(const json& j, const std::set<std::string>& allowed, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where + ": unknown key '" + key + "' (known: " + list + ")");
    }
  }
}

std::optional<double> opt_number(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  if (!j.at(key).is_number()) throw InputError(where + "." + key + ": must be a number");
  return j.at(key).get<double>();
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
    const auto a = opt_number(j[i], "start_s", w), b = opt_number(j[i], "end_s", w);
    if (!a || !b || !(*b > *a)) throw InputError(w + ": needs start_s < end_s");
    out.push_back({*a, *b, opt_string(j[i], "what", w).value_or("")});
  }
  return out;
}

json parse_json(const fs::path& file) {
  const std::string text = read_text(file, "check the path");
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

// --- recording.json ---------------------------------------------------------------------

struct ChannelMeta {
  std::string name, column, unit, kind, part;
  bool calibrate = false;
  calib::GyroDatasheet sheet;
};

struct RecordingMeta {
  std::optional<double> sample_rate_Hz, release_t_s, lsb_V, vref_V;
  std::optional<int> bits;
  std::optional<std::vector<calib::TimeWindow>> rest_periods;
  std::vector<ChannelMeta> channels;
};

RecordingMeta read_recording_json(const fs::path& file) {
  const json j = parse_json(file);
  const std::string w = file.string();
  if (!j.is_object()) throw InputError(w + ": must be a JSON object");
  RecordingMeta m;
  try {
    if (j.contains("format") && j["format"] != "gyrorig-recording/1") {
      throw InputError(w + ": format '" + j["format"].dump() + "' is not gyrorig-recording/1");
    }
    m.sample_rate_Hz = opt_number(j, "sample_rate_Hz", w);
    m.release_t_s = opt_number(j, "release_t_s", w);
    if (j.contains("adc")) {
      m.lsb_V = opt_number(j["adc"], "lsb_V", w + ".adc");
      m.vref_V = opt_number(j["adc"], "vref_V", w + ".adc");
      if (const auto b = opt_number(j["adc"], "bits", w + ".adc")) m.bits = static_cast<int>(*b);
    }
    if (j.contains("rest_periods"))
      m.rest_periods = read_windows(j["rest_periods"], w + ".rest_periods");
    if (j.contains("channels")) {
      for (const auto& c : j["channels"]) {
        ChannelMeta ch;
        ch.name = opt_string(c, "name", w + ".channels").value_or("");
        ch.column = opt_string(c, "column", w + ".channels").value_or(ch.name + "_V");
        ch.unit = opt_string(c, "unit", w + ".channels").value_or("V");
        ch.kind = opt_string(c, "kind", w + ".channels").value_or("");
        ch.calibrate = c.value("calibrate", false);
        ch.sheet.part = opt_string(c, "part", w + ".channels").value_or("");
        const std::string cw = w + ".channels." + ch.name;
        ch.sheet.nominal_scale_V_per_dps =
            opt_number(c, "nominal_scale_V_per_dps", cw).value_or(std::nan(""));
        ch.sheet.scale_tolerance_pct =
            opt_number(c, "scale_tolerance_pct", cw).value_or(std::nan(""));
        ch.sheet.nominal_zero_rate_V =
            opt_number(c, "nominal_zero_rate_V", cw).value_or(std::nan(""));
        ch.sheet.full_scale_dps = opt_number(c, "full_scale_dps", cw).value_or(std::nan(""));
        m.channels.push_back(ch);
      }
    }
  } catch (const json::exception& e) {
    throw InputError(w + ": " + e.what());
  }
  return m;
}

double time_scale(const std::string& unit, const std::string& where) {
  if (unit == "s") return 1.0;
  if (unit == "ms") return 1e-3;
  if (unit == "us") return 1e-6;
  throw InputError(where + ": time unit '" + unit + "' is not s, ms or us");
}

void check_time(const Csv& csv, const Eigen::VectorXd& t, const std::string& col) {
  const Eigen::Index n = t.size();
  if (n < 3) throw InputError(csv.file.string() + ": fewer than 3 rows of data");
  std::vector<double> dt(static_cast<std::size_t>(n - 1));
  for (Eigen::Index i = 1; i < n; ++i) {
    const double d = t(i) - t(i - 1);
    if (!(d > 0.0)) {
      throw InputError(csv.file.string() + " line " + std::to_string(csv.line[i]) + ": time " +
                       num(t(i)) + " s is " + (d == 0.0 ? "the same as" : "before") +
                       " the previous line's " + num(t(i - 1)) + " s (" +
                       (d == 0.0 ? "duplicated" : "non-monotonic") + " time in column '" + col +
                       "'); the time stamps must increase: remove the repeated or misordered rows");
    }
    dt[static_cast<std::size_t>(i - 1)] = d;
  }
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double med = sorted[sorted.size() / 2];
  for (Eigen::Index i = 1; i < n; ++i) {
    const double d = dt[static_cast<std::size_t>(i - 1)];
    if (std::abs(d - med) > 0.05 * med) {
      throw InputError(csv.file.string() + " line " + std::to_string(csv.line[i]) +
                       ": the time step is " + num(d) + " s where the usual step is " + num(med) +
                       " s (a gap, dropped samples or jitter); the filters need a uniform sample "
                       "clock: recalibrate a stretch without gaps");
    }
  }
}

void check_not_constant(const Csv& csv, const Eigen::VectorXd& v, const std::string& col,
                        const std::string& what) {
  if (v.size() > 0 && v.maxCoeff() - v.minCoeff() <= 0.0) {
    throw InputError(csv.file.string() + ", column '" + col + "': constant (" + num(v(0)) +
                     " on every line): " + what);
  }
}

calib::PotStaticTable read_pot_static(const fs::path& file, bool counts, double volts_per_count) {
  // The header decides: pot_V (volts) or pot_counts (ADC counts, the recording's ADC).
  const Csv probe = read_csv(file, {});
  const auto has = [&](const char* c) {
    return std::find(probe.header.begin(), probe.header.end(), c) != probe.header.end();
  };
  const bool in_counts = !has("pot_V") && has("pot_counts");
  if (in_counts && !counts && !(volts_per_count > 0.0)) {
    throw InputError(file.string() +
                     ": pot_counts needs the ADC: give --adc-bits and --adc-vref-V");
  }
  const std::string vcol = in_counts ? "pot_counts" : "pot_V";
  const std::string scol = in_counts ? "pot_std_counts" : "pot_std_V";
  const bool with_std = has(scol.c_str());
  std::vector<ColumnRequest> req{{"trial", "number the trials 1..N"},
                                 {"angle_deg", "give the protractor angle of each hold"},
                                 {vcol, "give the mean pot voltage of each hold (pot_V)"}};
  if (with_std) req.push_back({scol, ""});
  const Csv csv = read_csv(file, req);
  const double scale = in_counts ? volts_per_count : 1.0;
  calib::PotStaticTable t;
  for (Eigen::Index i = 0; i < csv.columns[0].size(); ++i) {
    const double trial = csv.columns[0](i);
    if (trial != std::round(trial)) {
      throw InputError(file.string() + " line " + std::to_string(csv.line[i]) +
                       ": trial must be a whole number");
    }
    t.trial.push_back(static_cast<int>(trial));
    t.angle_deg.push_back(csv.columns[1](i));
    t.pot_V.push_back(csv.columns[2](i) * scale);
    if (with_std) t.pot_std_V.push_back(csv.columns[3](i) * scale);
  }
  return t;
}

}  // namespace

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
  if (!ok)
    throw InputError("--rest '" + text + "': give START:END in seconds, START < END, e.g. 0:4.9");
  return {a, b, "given"};
}

InputMapping read_mapping_file(const fs::path& file) {
  const json j = parse_json(file);
  const std::string w = file.string();
  check_keys(j,
             {"recording", "metadata", "pot_static", "time", "pot", "units", "adc", "gyros",
              "rest_periods", "release_t_s", "pot_calibration", "datasheet"},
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
    if (j.contains("time")) {
      check_keys(j["time"], {"column", "unit", "sample_rate_Hz"}, w + ".time");
      if (j["time"].contains("column") && j["time"]["column"].is_null()) {
        m.time_column = "";
      } else {
        m.time_column = opt_string(j["time"], "column", w + ".time");
      }
      m.time_unit = opt_string(j["time"], "unit", w + ".time");
      m.sample_rate_Hz = opt_number(j["time"], "sample_rate_Hz", w + ".time");
    }
    if (j.contains("pot")) {
      check_keys(j["pot"], {"column"}, w + ".pot");
      m.pot_column = opt_string(j["pot"], "column", w + ".pot");
    }
    m.units = opt_string(j, "units", w);
    if (j.contains("adc")) {
      check_keys(j["adc"], {"bits", "vref_V"}, w + ".adc");
      if (const auto b = opt_number(j["adc"], "bits", w + ".adc"))
        m.adc_bits = static_cast<int>(*b);
      m.adc_vref_V = opt_number(j["adc"], "vref_V", w + ".adc");
    }
    if (j.contains("gyros")) {
      if (!j["gyros"].is_array()) throw InputError(w + ".gyros: must be a list");
      for (std::size_t i = 0; i < j["gyros"].size(); ++i) {
        const json& g = j["gyros"][i];
        const std::string gw = w + ".gyros[" + std::to_string(i) + "]";
        check_keys(g,
                   {"name", "column", "part", "nominal_scale_V_per_dps", "scale_tolerance_pct",
                    "nominal_zero_rate_V", "full_scale_dps"},
                   gw);
        GyroColumn c;
        c.column = opt_string(g, "column", gw).value_or("");
        if (c.column.empty()) throw InputError(gw + ": needs a column");
        c.name = opt_string(g, "name", gw).value_or(c.column);
        c.part = opt_string(g, "part", gw);
        c.nominal_scale_V_per_dps = opt_number(g, "nominal_scale_V_per_dps", gw);
        c.scale_tolerance_pct = opt_number(g, "scale_tolerance_pct", gw);
        c.nominal_zero_rate_V = opt_number(g, "nominal_zero_rate_V", gw);
        c.full_scale_dps = opt_number(g, "full_scale_dps", gw);
        m.gyros.push_back(c);
      }
    }
    if (j.contains("rest_periods"))
      m.rest_periods = read_windows(j["rest_periods"], w + ".rest_periods");
    m.release_t_s = opt_number(j, "release_t_s", w);
    if (j.contains("pot_calibration")) {
      check_keys(j["pot_calibration"], {"slope_V_per_deg", "offset_V"}, w + ".pot_calibration");
      m.pot_slope_V_per_deg =
          opt_number(j["pot_calibration"], "slope_V_per_deg", w + ".pot_calibration");
      m.pot_offset_V = opt_number(j["pot_calibration"], "offset_V", w + ".pot_calibration");
    }
    if (j.contains("datasheet")) {
      const std::string dw = w + ".datasheet";
      check_keys(j["datasheet"],
                 {"part", "nominal_scale_V_per_dps", "scale_tolerance_pct", "nominal_zero_rate_V"},
                 dw);
      m.part = opt_string(j["datasheet"], "part", dw);
      m.nominal_scale_V_per_dps = opt_number(j["datasheet"], "nominal_scale_V_per_dps", dw);
      m.scale_tolerance_pct = opt_number(j["datasheet"], "scale_tolerance_pct", dw);
      m.nominal_zero_rate_V = opt_number(j["datasheet"], "nominal_zero_rate_V", dw);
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
  take(m.sample_rate_Hz, over.sample_rate_Hz);
  take(m.pot_column, over.pot_column);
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
  return m;
}

LoadedInputs load_calibration_inputs(const fs::path& dir, const InputMapping& m) {
  LoadedInputs out;
  auto& in = out.input;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder");

  out.recording_csv = m.recording_csv.value_or(dir / "recording.csv");
  if (!fs::exists(out.recording_csv, ec)) {
    throw InputError(out.recording_csv.string() +
                     ": not found; run gyrorig simulate --out DIR, or give the logger's file "
                     "with --recording FILE");
  }
  RecordingMeta meta;
  if (!m.no_recording_json) {
    if (m.recording_json) {
      if (!fs::exists(*m.recording_json, ec)) {
        throw InputError(m.recording_json->string() + ": not found (given as the metadata file)");
      }
      out.recording_json = *m.recording_json;
    } else if (fs::exists(dir / "recording.json", ec)) {
      out.recording_json = dir / "recording.json";
    }
    if (out.recording_json) meta = read_recording_json(*out.recording_json);
  }
  const std::string meta_name = out.recording_json ? out.recording_json->filename().string() : "";

  // Columns and units.
  const std::string time_col = m.time_column.value_or("t_s");
  const double t_scale = time_scale(m.time_unit.value_or("s"), "--time-unit");
  std::string pot_col = m.pot_column.value_or("");
  if (pot_col.empty()) {
    pot_col = "pot_V";
    for (const auto& c : meta.channels) {
      if (c.kind == "potentiometer") pot_col = c.column;
    }
  }
  std::vector<GyroColumn> gyros = m.gyros;
  if (gyros.empty()) {
    for (const auto& c : meta.channels) {
      if (c.kind == "gyro" && c.calibrate) gyros.push_back({c.name, c.column, {}, {}, {}, {}, {}});
    }
  }
  if (gyros.empty()) {
    throw InputError(out.recording_json
                         ? meta_name +
                               " marks no gyro channel with \"calibrate\": true; name the "
                               "gyro axes to calibrate with --gyro NAME=COLUMN"
                         : "no gyro channel to calibrate: without recording.json, name them with "
                           "--gyro NAME=COLUMN (or \"gyros\" in a mapping file)");
  }
  out.units = m.units.value_or("V");
  if (out.units != "V" && out.units != "counts") {
    throw InputError("--units '" + out.units + "': give V or counts");
  }
  const std::optional<int> bits = m.adc_bits ? m.adc_bits : meta.bits;
  const std::optional<double> vref = m.adc_vref_V ? m.adc_vref_V : meta.vref_V;
  double volts_per_count = 0.0;
  if (bits && vref) {
    if (*bits < 1 || *bits > 32 || !(*vref > 0.0)) {
      throw InputError("ADC: bits must be 1..32 and vref_V positive");
    }
    volts_per_count = *vref / std::ldexp(1.0, *bits);
  }
  if (out.units == "counts" && !(volts_per_count > 0.0)) {
    throw InputError("--units counts needs the ADC: give --adc-bits N and --adc-vref-V V");
  }
  const double lsb = out.units == "counts" ? volts_per_count : meta.lsb_V.value_or(volts_per_count);
  const double to_V = out.units == "counts" ? volts_per_count : 1.0;
  in.pot_lsb_V = in.gyro_lsb_V = lsb;

  // The recording itself.
  std::vector<ColumnRequest> req;
  const bool has_time = !time_col.empty();
  if (has_time) {
    req.push_back({time_col,
                   "name the time column with --time-column (or give --time-column '' "
                   "and --sample-rate-Hz for a file without one)"});
  }
  req.push_back({pot_col, "name the potentiometer column with --pot-column"});
  for (const auto& g : gyros)
    req.push_back({g.column, "name the gyro columns with --gyro NAME=COLUMN"});
  const Csv csv = read_csv(out.recording_csv, req);
  std::size_t k = 0;
  out.rows = csv.line.empty() ? 0 : static_cast<Eigen::Index>(csv.line.size());
  if (has_time) {
    in.t_s = csv.columns[k++] * t_scale;
    check_time(csv, in.t_s, time_col);
  } else {
    const std::optional<double> rate = m.sample_rate_Hz ? m.sample_rate_Hz : meta.sample_rate_Hz;
    if (!rate || !(*rate > 0.0)) {
      throw InputError("no time column: give the logger's rate with --sample-rate-Hz");
    }
    in.t_s = Eigen::VectorXd::LinSpaced(out.rows, 0.0, static_cast<double>(out.rows - 1)) / *rate;
    if (out.rows < 3) throw InputError(out.recording_csv.string() + ": fewer than 3 rows of data");
  }
  in.pot_V = csv.columns[k++] * to_V;
  check_not_constant(csv, in.pot_V, pot_col,
                     "the pendulum never moved, or this is not the potentiometer's column");
  for (const auto& g : gyros) {
    calib::GyroSignal s;
    s.name = g.name;
    s.V = csv.columns[k++] * to_V;
    check_not_constant(csv, s.V, g.column, "is the gyro connected, and is this its column?");
    // Datasheet: the gyro's own entry, then recording.json's channel, then the defaults.
    calib::GyroDatasheet sheet;
    for (const auto& c : meta.channels) {
      if (c.column == g.column) sheet = c.sheet;
    }
    auto pick = [](double& dst, const std::optional<double>& own,
                   const std::optional<double>& dflt) {
      if (own) {
        dst = *own;
      } else if (std::isnan(dst) && dflt) {
        dst = *dflt;
      }
    };
    pick(sheet.nominal_scale_V_per_dps, g.nominal_scale_V_per_dps, m.nominal_scale_V_per_dps);
    pick(sheet.scale_tolerance_pct, g.scale_tolerance_pct, m.scale_tolerance_pct);
    pick(sheet.nominal_zero_rate_V, g.nominal_zero_rate_V, m.nominal_zero_rate_V);
    pick(sheet.full_scale_dps, g.full_scale_dps, std::nullopt);
    if (g.part) {
      sheet.part = *g.part;
    } else if (sheet.part.empty() && m.part) {
      sheet.part = *m.part;
    }
    s.datasheet = sheet;
    in.gyros.push_back(std::move(s));
    out.gyro_columns.push_back(g.column);
  }

  // When the pendulum was still, and when it was let go.
  if (m.rest_periods) {
    in.rest_periods = *m.rest_periods;
  } else if (meta.rest_periods) {
    in.rest_periods = *meta.rest_periods;
  }
  if (in.rest_periods.empty()) {
    throw InputError(
        std::string("no rest period: ") +
        (out.recording_json ? meta_name + " lists none" : "there is no recording.json") +
        "; say when the pendulum was still with --rest START:END (seconds), e.g. "
        "--rest 0:4.9");
  }
  for (const auto& w : in.rest_periods) {
    Eigen::Index inside = 0;
    for (Eigen::Index i = 0; i < in.t_s.size(); ++i)
      inside += (in.t_s(i) >= w.start_s && in.t_s(i) <= w.end_s);
    if (inside < 10) {
      throw InputError("rest period " + num(w.start_s) + ":" + num(w.end_s) + " s holds " +
                       std::to_string(inside) + " samples of " +
                       out.recording_csv.filename().string() + " (which spans " + num(in.t_s(0)) +
                       " to " + num(in.t_s(in.t_s.size() - 1)) +
                       " s); give a rest period inside the recording");
    }
  }
  in.release_t_s = m.release_t_s ? m.release_t_s : meta.release_t_s;

  // The potentiometer's calibration.
  if (m.pot_slope_V_per_deg || m.pot_offset_V) {
    if (!m.pot_slope_V_per_deg || !m.pot_offset_V) {
      throw InputError("give both --pot-slope-V-per-deg and --pot-offset-V, or a pot_static.csv");
    }
    try {
      in.pot_given = calib::pot_fit_from_line(*m.pot_slope_V_per_deg, *m.pot_offset_V);
    } catch (const calib::CalibError& e) {
      throw InputError(std::string("--pot-slope-V-per-deg/--pot-offset-V: ") + e.what());
    }
  } else {
    const fs::path p = m.pot_static_csv.value_or(dir / "pot_static.csv");
    if (!fs::exists(p, ec)) {
      throw InputError(p.string() +
                       ": not found; give the static calibration with --pot-static "
                       "FILE, or --pot-slope-V-per-deg and --pot-offset-V");
    }
    out.pot_static_csv = p;
    in.pot_static = read_pot_static(p, out.units == "counts", volts_per_count);
  }
  return out;
}

}  // namespace gyrorig::app
