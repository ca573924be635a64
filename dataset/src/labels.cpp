#include "labels.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>

#include "gyrorig/core/units.hpp"
#include "gyrorig/io/truth_files.hpp"
#include "gyrorig/pipeline/comparison_fields.hpp"
#include "gyrorig/sim/rig_model.hpp"

namespace gyrorig::dataset::detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void add(TrialRecord& r, std::string path, std::string unit, double v) {
  r.labels.push_back(Label{std::move(path), std::move(unit), v});
}

// Every number (and bool, as 0/1) of truth.json under as_built/, by its JSON path, an array's
// elements as path/0, path/1, ... with the array's unit; text is in truth_json.
void flatten(TrialRecord& r, const nlohmann::json& j, const std::string& path,
             const std::string& key) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(r, v, path + "/" + k, k);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      flatten(r, j[i], path + "/" + std::to_string(i), key);
  } else if (j.is_number()) {
    add(r, path, unit_of_key(key), j.get<double>());
  } else if (j.is_boolean()) {
    add(r, path, "1", j.get<bool>() ? 1.0 : 0.0);
  }
}

void add_method(TrialRecord& r, const std::string& q, const pipeline::MethodComparison& m) {
  for (const auto& f : pipeline::kMethodNumbers) add(r, q + f.name, f.unit, m.*f.member);
  add(r, q + pipeline::kCoversField, "1", m.covers ? 1.0 : 0.0);
}

void add_calibration(TrialRecord& r, const pipeline::TruthComparison& c) {
  for (const auto& ch : c.channels) {
    const std::string p = "calibration/" + ch.channel + "/";
    for (const auto& f : pipeline::kChannelNumbers) add(r, p + f.name, f.unit, ch.*f.member);
    for (const auto& m : ch.methods) add_method(r, p + m.method + "/", m);
    for (const auto& m : ch.encoder_methods) add_method(r, p + "encoder/" + m.method + "/", m);
  }
}

// Per gyro channel: gyrorig's white rate noise N and rate random walk K, and the same in the
// continuous-time units Kalibr's imu.yaml and Allan-variance tools take (radians).
void add_noise(TrialRecord& r, const scene::Scene& scene, const sensors::SuiteRecording& rec) {
  for (const auto& ch : rec.channels) {
    if (ch.kind != sensors::ChannelKind::kGyro) continue;
    const auto& a = scene.sensors.board.gyro.axes.at(static_cast<std::size_t>(ch.index));
    const std::string p = "noise/" + ch.name + "/";
    add(r, p + "noise_density_dps_per_rtHz", "deg/s/sqrt(Hz)", a.noise_density_dps_per_rtHz);
    add(r, p + "rate_random_walk_dps_per_rts", "(deg/s)/sqrt(s)", a.rate_random_walk_dps_per_rts);
    add(r, p + "bias_instability_dps", "deg/s", a.bias_instability_dps);
    add(r, p + "gyroscope_noise_density", "rad/s/sqrt(Hz)",
        a.noise_density_dps_per_rtHz * core::kRadPerDeg);
    add(r, p + "gyroscope_random_walk", "rad/s^2/sqrt(Hz)",
        a.rate_random_walk_dps_per_rts * core::kRadPerDeg);
  }
}

}  // namespace

std::vector<Column> recording_columns(const sensors::SuiteRecording& r) {
  std::vector<Column> c;
  c.push_back(
      Column{"t_s", "s", std::vector<double>(r.t_s.data(), r.t_s.data() + r.t_s.size()), {}, {}});
  c.push_back(nanoseconds_column(c.front(), "recording"));
  for (Eigen::Index k = 0; k < r.V.cols(); ++k) {
    Column col{r.channels[static_cast<std::size_t>(k)].name + "_V", "V", {}, {}, {}};
    col.values.resize(static_cast<std::size_t>(r.V.rows()));
    for (Eigen::Index i = 0; i < r.V.rows(); ++i)
      col.values[static_cast<std::size_t>(i)] = r.V(i, k);
    c.push_back(std::move(col));
  }
  return c;
}

std::vector<Column> truth_columns(const sim::TruthTrace& t) {
  // Adding 0.0 turns -0 into 0, as truth.csv does.
  const auto deg = [](const std::vector<double>& rad) {
    std::vector<double> out(rad.size());
    for (std::size_t k = 0; k < rad.size(); ++k) out[k] = rad[k] * core::kDegPerRad + 0.0;
    return out;
  };
  std::vector<Column> c;
  c.push_back(Column{"t_s", "s", t.t_s, {}, {}});
  c.push_back(nanoseconds_column(c.front(), "truth"));
  c.push_back(Column{"theta_deg", "deg", deg(t.theta_rad), {}, {}});
  c.push_back(Column{"omega_dps", "deg/s", deg(t.omega_rad_s), {}, {}});
  c.push_back(Column{"alpha_dps2", "deg/s^2", deg(t.alpha_rad_s2), {}, {}});
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    Column w{std::string("imu_w") + axes[a] + "_dps", "deg/s", {}, {}, {}};
    for (const auto& v : t.imu_w_I_rad_s) w.values.push_back(v[a] * core::kDegPerRad + 0.0);
    c.push_back(std::move(w));
  }
  for (int a = 0; a < 3; ++a) {
    Column f{std::string("imu_f") + axes[a] + "_m_s2", "m/s^2", {}, {}, {}};
    for (const auto& v : t.imu_f_I_m_s2) f.values.push_back(v[a] + 0.0);
    c.push_back(std::move(f));
  }
  return c;
}

nlohmann::json truth_json(const pipeline::TrialResult& trial, double truth_rate_Hz) {
  const auto& p = *trial.physics;
  const auto& s = trial.sensors;
  nlohmann::json sensors = io::sensors_truth_json(trial.scene, s.recording, s.pot_static,
                                                  s.gyro_truth, p.motion.rate_Hz);
  return io::truth_json(trial.scene, p.trace, truth_rate_Hz, p.constants, p.second_order(),
                        std::move(sensors));
}

void add_labels(TrialRecord& r, const DatasetSpec& spec, const pipeline::TrialResult& trial,
                const nlohmann::json& truth) {
  flatten(r, truth, "as_built", "");
  for (std::size_t k = 0; k < spec.params.size(); ++k) {
    // A list may hold text (a part name): only numbers are labels; the text is in /index.
    char* end = nullptr;
    const double v = std::strtod(r.drawn[k].c_str(), &end);
    if (end == r.drawn[k].c_str() || *end != '\0') continue;
    add(r, "drawn/" + spec.params[k].key, unit_of_key(spec.params[k].key), v);
  }
  if (trial.comparison) add_calibration(r, *trial.comparison);
  add_noise(r, trial.scene, trial.sensors.recording);
}

std::vector<double> key_labels(const DatasetSpec& spec, const pipeline::TrialResult& trial) {
  std::vector<double> v = {trial.physics->constants.omega_n_rad_s, trial.physics->constants.zeta};
  for (const auto& name : spec.channels) {
    const auto* ch = trial.comparison ? trial.comparison->channel(name) : nullptr;
    const auto* ls = ch ? ch->method("least_squares") : nullptr;
    v.push_back(ch ? ch->truth_scale_V_per_dps : kNaN);
    v.push_back(ls ? ls->scale_V_per_dps : kNaN);
    v.push_back(ls ? ls->relative_error_pct : kNaN);
  }
  return v;
}

}  // namespace gyrorig::dataset::detail
