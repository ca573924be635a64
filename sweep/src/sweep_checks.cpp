// The checks of a sweep file against its base scene: every key applied to the scene, the
// objective against the results' columns, and the scene's calibrated channels.
#include <nlohmann/json.hpp>

#include "gyrorig/io/recording_files.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/suite.hpp"
#include "gyrorig/sweep/calibration_keys.hpp"
#include "gyrorig/sweep/yaml_checks.hpp"
#include "sweep_checks.hpp"

namespace gyrorig::sweep {

std::vector<std::string> calibrated_channels(const scene::Scene& scene) {
  // recording.json's channel list says which gyros calibrate reads (the ones along the pivot).
  sensors::SuiteRecording plan;
  plan.channels = sensors::logged_channels(scene.sensors);
  std::vector<std::string> out;
  const nlohmann::json meta = io::recording_json(scene, plan);
  for (const auto& c : meta["channels"]) {
    if (c.value("kind", "") == "gyro" && c.value("calibrate", false)) {
      out.push_back(c["name"].get<std::string>());
    }
  }
  return out;
}

}  // namespace gyrorig::sweep

namespace gyrorig::sweep::detail {

namespace {

// One key at one value on the base scene (or the calibration options).
void check_key(const SweepSpec& s, const SweptKey& k, const std::string& section,
               const std::string& text) {
  try {
    if (k.is_calibration()) {
      calib::CalibrationOptions o;
      set_calibration_option(o, k.key.substr(std::string(kCalibratePrefix).size()), text);
    } else {
      scene::load_scene(s.base, {k.key + "=" + text});
    }
  } catch (const core::InputError& e) {
    throw core::InputError(core::Where{s.file, k.line, section + "." + k.key},
                           "at " + text + ": " + e.what());
  }
}

}  // namespace

void check_keys_on_base(const SweepSpec& s) {
  for (const auto& k : s.grid) {
    for (const auto& v : k.values.values) check_key(s, k, "grid", v);
  }
  for (const auto& k : s.sample.params) check_key(s, k, "sample.params", k.values.text_at(0.5));
}

void default_objective(SweepSpec& s) {
  if (s.channels.empty()) {
    throw core::InputError(core::Where{s.base, 0, ""},
                           "the base scene has no gyro along the pivot to calibrate");
  }
  s.objective.column = s.channels.front() + ".least_squares.scale_err_pct";
  s.objective.metric = s.objective.column;
}

void read_objective(SweepSpec& s, const YAML::Node& n) {
  default_objective(s);
  if (!n) return;
  s.objective = Objective{};
  check_mapping(n, s.file, "objective");
  if (n.size() != 1 || !(n["minimize"] || n["maximize"])) {
    fail_at(n, s.file, "objective", "expected {minimize: METRIC} or {maximize: METRIC}");
  }
  s.objective.minimize = bool(n["minimize"]);
  const YAML::Node m = n.begin()->second;
  const std::string key = "objective." + n.begin()->first.Scalar();
  if (!m.IsScalar()) fail_at(m, s.file, key, "expected a results column");
  s.objective.metric = m.Scalar();
  s.objective.line = m.Mark().line + 1;
  const auto columns = metric_columns(s.channels);
  for (const auto& c : columns) {
    if (c == s.objective.metric) s.objective.column = c;
  }
  // Without a channel: the first calibrated channel that has it.
  for (const auto& ch : s.channels) {
    for (const auto& c : columns) {
      if (s.objective.column.empty() && c == ch + "." + s.objective.metric) s.objective.column = c;
    }
  }
  if (s.objective.column.empty()) {
    fail_at(m, s.file, key,
            "'" + s.objective.metric + "' names no results column (e.g. " + columns[4] +
                ", least_squares.ci95_width_pct, zeta)");
  }
}

}  // namespace gyrorig::sweep::detail
