// The sensors stage of `gyrorig simulate`: runs the scene's sensor suite and logger on the
// motion truth and writes what the lab would have (formats: docs/formats.md), returning the
// as-built truth for truth.json.
#include "sensors_stage.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

#include "atomic_file.hpp"
#include "commands.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sensors/spec_error.hpp"
#include "gyrorig/sensors/suite.hpp"
#include "gyrorig/sensors/suite_fields.hpp"

namespace gyrorig::app {

namespace {

using nlohmann::json;
using sensors::ChannelKind;

// The lab aligned an axis with the pivot if it is within this of the pivot axis.
constexpr double kAlignedCos = 0.98480775301220806;  // cos 10 deg
const char* const kAxis[] = {"x", "y", "z"};

// Shortest text that reads back as the same double, independent of the locale: values on the
// ADC grid come back exactly.
void append_number(std::string& out, double v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), r.ptr);
}

json vec3(const std::array<double, 3>& v) { return json::array({v[0], v[1], v[2]}); }
json vec3(const Eigen::Vector3d& v) { return json::array({v[0], v[1], v[2]}); }

// Writes a struct's fields (sensors/suite_fields.hpp) under their keys, nested structs as
// objects; a part's axes are left to the caller, which writes one object per channel.
class TruthWriter {
 public:
  explicit TruthWriter(json& out) : out_(out) {}
  template <class T>
  void field(const char* key, const T& v, const core::FieldInfo& info) {
    if (!info.has(core::kNotInTruth)) out_[key] = v;
  }
  void field(const char* key, const std::array<double, 3>& v, const core::FieldInfo& info) {
    if (!info.has(core::kNotInTruth)) out_[key] = vec3(v);
  }
  template <class S>
  void child(const char* key, const S& sub, const core::FieldInfo& info) {
    child(key, sub, info, [](auto& v, auto& s) { visit_fields(v, s); });
  }
  template <class S, class Fn>
  void child(const char* key, const S& sub, const core::FieldInfo& info, Fn fn) {
    if (info.has(core::kNotInTruth)) return;
    json inner = json::object();
    TruthWriter writer(inner);
    fn(writer, sub);
    out_[key] = std::move(inner);
  }
  template <class S>
  void keyed(const char*, const std::vector<S>&, const core::FieldInfo&, std::string S::*) {}
  template <class S, class Reload>
  void preset(const char*, const S&, const std::string&, const core::FieldInfo&, Reload) {}

 private:
  json& out_;
};

template <class S>
json truth_fields(const S& spec) {
  json out = json::object();
  TruthWriter writer(out);
  visit_fields(writer, spec);
  return out;
}

// The datasheet bandwidth of an output, from the part's preset (never the as-built corner).
double nominal_bandwidth_Hz(const sensors::BoardSpec& b, const std::string& output) {
  for (const auto& a : sensors::gyro_preset(b.gyro.part, b.supply_V).axes) {
    if (a.output == output) return a.lpf.corner_Hz;
  }
  return 0.0;
}

// Pivot axis (z of the arm frame B) in the board frame I: the third row of R_BI.
Eigen::Vector3d pivot_axis_I(const sim::RigSpec& rig) {
  return sensors::rotation_xyz_deg(rig.imu.mounting_rpy_deg).row(2).transpose();
}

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
      {"format", "gyrorig-recording/1"},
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

json pot_truth(const scene::Scene& scene, double rate_Hz) {
  const auto& s = scene.sensors;
  const sensors::Potentiometer pot(s.potentiometer, s.opamp, rate_Hz);
  constexpr double d = M_PI / 180.0;
  // The noise-free transfer at the static calibration's angles, and its least-squares line:
  // what a perfect static calibration would find.
  json table = json::array();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const auto angles = sensors::pot_static_angles_deg(s.pot_static);
  for (const double a : angles) {
    const double v = pot.static_V(a * d);
    table.push_back({{"angle_deg", a}, {"V", v}});
    sx += a;
    sy += v;
    sxx += a * a;
    sxy += a * v;
  }
  const double n = static_cast<double>(angles.size());
  const double den = n * sxx - sx * sx;
  const double fit_slope = den > 0.0 ? (n * sxy - sx * sy) / den : 0.0;
  const double h = 1e-3;  // deg: central difference of a smooth polynomial
  json out = truth_fields(s.potentiometer);
  out["opamp"] = truth_fields(s.opamp);
  out.update({
      {"kind", "potentiometer"},
      {"linearity_shape", "P3(x), x = (theta + offset) / (travel / 2), clamped to the track"},
      {"V_at_zero_deg", pot.static_V(0.0)},
      {"slope_V_per_deg_at_zero", (pot.static_V(h * d) - pot.static_V(-h * d)) / (2 * h)},
      {"static_fit_slope_V_per_deg", fit_slope},
      {"static_fit_intercept_V", n > 0 ? (sy - fit_slope * sx) / n : 0.0},
      {"static_table", table},
  });
  return out;
}

json gyro_truth(const scene::Scene& scene, const sensors::MotionTruth& m, int index,
                double rest_drift_dps, double drift_dps) {
  const auto& b = scene.sensors.board;
  const sensors::RateGyro g(b, index, m.rate_Hz);
  const auto& a = g.axis();
  const Eigen::Vector3d pivot = pivot_axis_I(scene.rig);
  // What the output averages to over the hold at the stopper: zero-rate output plus the
  // g-sensitivity, the slow bias and the temperature term, at the as-built sensitivity.
  const auto rest_n = static_cast<Eigen::Index>(
      std::clamp(std::floor(m.release_t_s * m.rate_Hz), 1.0, static_cast<double>(m.t_s.size())));
  const double sensed_rest = g.sensed_rate_dps(m).head(rest_n).mean();
  const double dT = b.temperature_C + b.temperature_ramp_C_per_s * 0.5 * m.t_s[rest_n - 1] -
                    b.reference_temperature_C;
  json out = truth_fields(a);
  out.update({
      {"kind", "gyro"},
      {"board", b.name},
      {"part", b.gyro.part},
      {"axis", kAxis[a.sense_axis]},
      {"misalignment_deg", vec3(b.gyro.misalignment_deg)},
      {"sensing_vector_I", vec3(g.sensing_vector())},
      // The sensitivity to the pendulum's rate: the sensing vector's component along the pivot.
      {"pivot_scale_V_per_dps", a.scale_V_per_dps * g.sensing_vector().dot(pivot)},
      {"rest_drift_mean_dps", rest_drift_dps},
      {"drift_mean_dps", drift_dps},
      {"rest_zero_rate_V", a.zero_rate_V + a.scale_V_per_dps * (sensed_rest + rest_drift_dps +
                                                                a.bias_tc_dps_per_C * dT)},
  });
  return out;
}

json accel_truth(const scene::Scene& scene, int index, double rate_Hz) {
  const auto& b = scene.sensors.board;
  const sensors::Accelerometer acc(b, index, rate_Hz);
  const auto& a = acc.axis();
  json out = truth_fields(a);
  out.update({
      {"kind", "accelerometer"},
      {"board", b.name},
      {"part", b.accel.part},
      {"axis", kAxis[a.sense_axis]},
      {"misalignment_deg", vec3(b.accel.misalignment_deg)},
      {"sensing_vector_I", vec3(acc.sensing_vector())},
  });
  return out;
}

}  // namespace

nlohmann::json record_sensors(const scene::Scene& scene, const sensors::MotionTruth& motion,
                              std::uint64_t seed, const std::filesystem::path& out_dir) {
  sensors::SuiteRecording rec;
  std::vector<sensors::PotStaticRow> rows;
  try {
    rec = sensors::record_suite(scene.sensors, motion, seed);
    rows = sensors::record_pot_static(scene.sensors, motion.rate_Hz, seed);
  } catch (const sensors::SpecError& e) {
    throw InputError(std::string("sensors.") + e.what() +
                     " (trial.internal_rate_Hz = " + std::to_string(motion.rate_Hz) + " Hz)");
  }
  ensure_directory(out_dir);
  write_file_atomic(out_dir / "recording.csv", recording_csv(rec));
  write_file_atomic(out_dir / "recording.json", recording_json(scene, rec).dump(2) + "\n");
  write_file_atomic(out_dir / "pot_static.csv", pot_static_csv(rows));

  const auto& s = scene.sensors;
  json truth = json::object();
  for (std::size_t i = 0; i < rec.channels.size(); ++i) {
    const auto& c = rec.channels[i];
    if (c.kind == ChannelKind::kPotentiometer) {
      truth[c.name] = pot_truth(scene, motion.rate_Hz);
    } else if (c.kind == ChannelKind::kGyro) {
      truth[c.name] = gyro_truth(scene, motion, c.index, rec.rest_drift_mean[i], rec.drift_mean[i]);
    } else {
      truth[c.name] = accel_truth(scene, c.index, motion.rate_Hz);
    }
    truth[c.name]["mux_slot"] = c.slot;
  }
  truth["logger"] = truth_fields(s.logger);
  truth["logger"].update({{"kind", "logger"}, {"lsb_V", rec.lsb_V}});
  truth["board"] = truth_fields(s.board);
  truth["board"]["kind"] = "board";
  json holds = json::array();
  for (const auto& row : rows) {
    holds.push_back({{"trial", row.trial},
                     {"angle_deg", row.angle_deg},
                     {"true_angle_deg", row.true_angle_deg}});
  }
  truth["pot_static"] = truth_fields(s.pot_static);
  truth["pot_static"].update({{"kind", "pot_static"}, {"holds", holds}});
  return truth;
}

}  // namespace gyrorig::app
