#include "gyrorig/io/recording_files.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/csv.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "json_read.hpp"
#include "json_write.hpp"

namespace gyrorig::io {

using core::InputError;
using namespace detail;
using nlohmann::json;
using sensors::ChannelKind;
namespace fs = std::filesystem;

namespace {

// The lab aligned an axis with the pivot if it is within this of the pivot axis.
constexpr double kAlignedCos = 0.98480775301220806;  // cos 10 deg

// The datasheet bandwidth of an output, from the part's preset (never the as-built corner).
double nominal_bandwidth_Hz(const sensors::BoardSpec& b, const std::string& output) {
  for (const auto& a : sensors::gyro_preset(b.gyro.part, b.supply_V).axes) {
    if (a.output == output) return a.lpf.corner_Hz;
  }
  return 0.0;
}

}  // namespace

std::string recording_csv(const sensors::SuiteRecording& r) {
  std::string out = "t_s";
  for (const auto& c : r.channels) out += "," + c.name + "_V";
  out += '\n';
  out.reserve(out.size() + static_cast<std::size_t>(r.t_s.size()) * (1 + r.channels.size()) * 12);
  for (Eigen::Index n = 0; n < r.t_s.size(); ++n) {
    append_number(out, r.t_s[n]);
    for (Eigen::Index c = 0; c < r.V.cols(); ++c) {
      out += ',';
      append_number(out, r.V(n, c));
    }
    out += '\n';
  }
  return out;
}

std::string pot_static_csv(const std::vector<sensors::PotStaticRow>& rows) {
  std::string out = "trial,angle_deg,pot_V,pot_std_V\n";
  for (const auto& row : rows) {
    out += std::to_string(row.trial);
    out += ',';
    append_number(out, row.angle_deg);
    out += ',';
    append_number(out, row.pot_V);
    out += ',';
    append_number(out, row.pot_std_V);
    out += '\n';
  }
  return out;
}

json recording_json(const scene::Scene& scene, const sensors::SuiteRecording& r) {
  const sensors::SuiteSpec& s = scene.sensors;
  const sensors::BoardSpec& b = s.board;
  const Eigen::Vector3d pivot = pivot_axis_I(scene.rig);
  json channels = json::array();
  for (const auto& c : r.channels) {
    json ch = {{"name", c.name}, {"column", c.name + "_V"}, {"unit", "V"}, {"mux_slot", c.slot}};
    if (c.kind == ChannelKind::kPotentiometer) {
      ch["kind"] = "potentiometer";
      ch["supply_V"] = s.potentiometer.supply_V;
      ch["electrical_travel_deg"] = s.potentiometer.electrical_travel_deg;
      ch["opamp_nominal_gain"] = s.opamp.nominal_gain;
    } else if (c.kind == ChannelKind::kGyro) {
      const auto& a = b.gyro.axes[static_cast<std::size_t>(c.index)];
      const double along = pivot[a.sense_axis];  // nominal axis, as the lab mounted it
      const bool aligned = std::fabs(along) >= kAlignedCos;
      ch["kind"] = "gyro";
      ch["board"] = b.name;
      ch["part"] = b.gyro.part;
      ch["output"] = a.output;
      ch["axis"] = kAxis[a.sense_axis];
      ch["calibrate"] = aligned;
      if (aligned) ch["pivot_axis_sign"] = along > 0.0 ? 1 : -1;
      ch["nominal_scale_V_per_dps"] = a.nominal_scale_V_per_dps;
      ch["scale_tolerance_pct"] = a.scale_tolerance_pct;
      ch["nominal_zero_rate_V"] = a.nominal_zero_rate_V;
      ch["full_scale_dps"] = a.full_scale_dps;
      ch["nominal_bandwidth_Hz"] = nominal_bandwidth_Hz(b, a.output);
    } else {
      const auto& a = b.accel.axes[static_cast<std::size_t>(c.index)];
      ch["kind"] = "accelerometer";
      ch["board"] = b.name;
      ch["part"] = b.accel.part;
      ch["axis"] = kAxis[a.sense_axis];
      ch["nominal_scale_V_per_g"] = a.nominal_scale_V_per_g;
      ch["nominal_zero_g_V"] = a.nominal_zero_g_V;
      ch["range_g"] = a.range_g;
    }
    channels.push_back(ch);
  }
  json rest = json::array();
  for (const auto& p : r.rest_periods) {
    rest.push_back({{"start_s", p.start_s}, {"end_s", p.end_s}, {"what", p.what}});
  }
  const auto& l = s.logger;
  return {
      {"format", kRecordingFormat},
      {"sample_rate_Hz", l.sample_rate_Hz},
      {"samples", r.t_s.size()},
      {"duration_s", r.t_s.size() > 0 ? r.t_s[r.t_s.size() - 1] : 0.0},
      {"adc",
       {{"bits", l.adc_bits},
        {"vref_V", l.vref_V},
        {"input_min_V", l.input_min_V},
        {"input_max_V", l.input_max_V},
        {"lsb_V", r.lsb_V}}},
      {"channel_skew_s", l.channel_skew_s},
      {"anti_alias", truth_fields(l.anti_alias)},
      {"release_t_s", r.release_t_s},
      {"rest_periods", rest},
      {"channels", channels},
  };
}

RecordingMeta recording_meta(const json& j, const std::string& w) {
  if (!j.is_object()) throw InputError(w + ": must be a JSON object");
  RecordingMeta m;
  try {
    if (j.contains("format") && j["format"] != kRecordingFormat) {
      throw InputError(w + ": format '" + j["format"].dump() + "' is not " +
                       std::string(kRecordingFormat));
    }
    m.sample_rate_Hz = opt_number(j, "sample_rate_Hz", w);
    m.release_t_s = opt_number(j, "release_t_s", w);
    if (j.contains("adc")) {
      m.lsb_V = opt_number(j["adc"], "lsb_V", w + ".adc");
      m.vref_V = opt_number(j["adc"], "vref_V", w + ".adc");
      m.bits = opt_int(j["adc"], "bits", w + ".adc");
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

calib::PotStaticTable read_pot_static_csv(const fs::path& file, bool counts,
                                          double volts_per_count) {
  // The header decides: pot_V (volts) or pot_counts (ADC counts, the recording's ADC).
  const CsvColumns probe = read_csv(file, {});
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
  const CsvColumns csv = read_csv(file, req);
  const double scale = in_counts ? volts_per_count : 1.0;
  calib::PotStaticTable t;
  for (Eigen::Index i = 0; i < csv.columns[0].size(); ++i) {
    const double trial = csv.columns[0](i);
    if (!is_int(trial)) {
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

RecordingMeta read_recording_json(const fs::path& file) {
  return recording_meta(parse_json_file(file), file.string());
}

calib::PotStaticTable pot_static_table(const std::vector<sensors::PotStaticRow>& rows) {
  calib::PotStaticTable t;
  for (const auto& r : rows) {
    t.trial.push_back(r.trial);
    t.angle_deg.push_back(r.angle_deg);
    t.pot_V.push_back(r.pot_V);
    t.pot_std_V.push_back(r.pot_std_V);
  }
  return t;
}

}  // namespace gyrorig::io
