// The checks of a sweep file against its base scene: every key applied to the scene, the
// objective against the results' columns, and the scene's calibrated channels.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "gyrorig/core/interrupt.hpp"

#include "gyrorig/io/recording_files.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/suite.hpp"
#include "gyrorig/sweep/calibration_keys.hpp"
#include "gyrorig/sweep/number_text.hpp"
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

std::optional<double> number_of(const std::string& text) {
  double v = 0.0;
  if (!YAML::convert<double>::decode(YAML::Node(text), v)) return std::nullopt;
  return v;
}

// A list's or a range's stand-ins: the smallest and the largest number, the first fraction,
// a 0, and every distinct word.
std::vector<std::string> discrete_probes(const Distribution& d) {
  std::vector<std::string> probes;
  std::set<std::string> words;
  std::optional<std::size_t> lo, hi, fraction, zero;
  double lo_v = 0.0, hi_v = 0.0;
  for (std::size_t i = 0; i < d.values.size(); ++i) {
    if (i % 65536 == 0) core::throw_if_interrupted();
    const auto v = number_of(d.values[i]);
    if (!v) {
      if (words.insert(d.values[i]).second) probes.push_back(d.values[i]);
      continue;
    }
    if (!lo || *v < lo_v) lo = i, lo_v = *v;
    if (!hi || *v > hi_v) hi = i, hi_v = *v;
    if (!fraction && std::floor(*v) != *v) fraction = i;
    if (!zero && *v == 0.0) zero = i;
  }
  for (const auto& i : {lo, hi, fraction, zero})
    if (i) probes.push_back(d.values[*i]);
  return probes;
}

}  // namespace

std::vector<std::string> probe_values(const Distribution& d) {
  std::vector<std::string> probes;
  switch (d.kind) {
    case DistributionKind::kList:
    case DistributionKind::kLinear:
      probes = discrete_probes(d);
      break;
    case DistributionKind::kNormal:
      probes = {number_text(d.a)};  // unbounded: no end to check
      break;
    default:  // uniform, log_uniform: both ends (a draw may round onto b), a fraction, 0
      probes = {number_text(d.a), number_text(d.b), d.text_at(0.5)};
      if (d.a < 0.0 && d.b > 0.0) probes.push_back("0");
  }
  std::vector<std::string> distinct;
  for (auto& p : probes)
    if (std::find(distinct.begin(), distinct.end(), p) == distinct.end())
      distinct.push_back(std::move(p));
  return distinct;
}

void check_keys_on_base(const SweepSpec& s) {
  const auto check = [&](const SweptKey& k, const std::string& section) {
    for (const auto& v : probe_values(k.values)) {
      core::throw_if_interrupted();
      check_key(s, k, section, v);
    }
  };
  for (const auto& k : s.grid) check(k, "grid");
  for (const auto& k : s.sample.params) check(k, "sample.params");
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
  const auto columns = metric_columns(s.channels, s.encoder);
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
