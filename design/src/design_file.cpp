#include "gyrorig/design/design_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/design/search.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sweep/calibration_keys.hpp"
#include "gyrorig/sweep/number_text.hpp"
#include "gyrorig/sweep/sweep_file.hpp"
#include "gyrorig/sweep/yaml_checks.hpp"

namespace gyrorig::design {

using sweep::detail::fail_at;
using sweep::detail::finite_number;
using sweep::detail::only_keys;
using sweep::detail::text_value;

bool Variable::is_calibration() const { return key.rfind(sweep::kCalibratePrefix, 0) == 0; }

double Variable::snap(double x) const {
  const double c = std::clamp(x, min, max);
  if (kind == VariableKind::kContinuous) return c;
  const double s = kind == VariableKind::kChoice ? 1.0 : step;
  // By index from min, so a stepped value is min + i step exactly as the text shows it.
  const double i = std::round((c - min) / s);
  return std::min(min + i * s, max);
}

std::string Variable::text_of(double x) const {
  const double v = snap(x);
  if (kind == VariableKind::kChoice) return choices[static_cast<std::size_t>(v)];
  return sweep::number_text(v);
}

const std::vector<std::string>& quantity_names() {
  static const std::vector<std::string> n = {"combined_uncertainty_pct",
                                             "expected_rms_error_pct",
                                             "peak_rate_fraction",
                                             "swing_s",
                                             "time_on_rig_s",
                                             "arm_mass_kg",
                                             "swing_beyond_table_deg"};
  return n;
}

std::string to_string(Quantity q) { return quantity_names()[static_cast<std::size_t>(q)]; }

namespace {

constexpr std::int64_t kMaxSeed = 9'223'372'036'854'775'807;
constexpr std::int64_t kMaxEvaluations = 100'000;
constexpr std::int64_t kMaxSeeds = 100'000;
constexpr std::size_t kMaxVariables = 16;
constexpr std::size_t kMaxChoices = 64;

std::string names_list() {
  std::string s;
  for (const auto& n : quantity_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

Quantity quantity_of(const YAML::Node& node, const std::string& name, const std::string& file,
                     const std::string& key) {
  const auto& n = quantity_names();
  const auto it = std::find(n.begin(), n.end(), name);
  if (it == n.end()) {
    fail_at(node, file, key,
            "'" + name + "' names nothing the model computes (one of: " + names_list() + ")");
  }
  return static_cast<Quantity>(it - n.begin());
}

// `key` at `text`, applied to the base scene or the calibration options as a sweep's key is:
// the scene's own range check speaks.
void check_on_base(const DesignSpec& s, const std::string& key, int line,
                   const std::string& section, const std::string& text) {
  try {
    if (key.rfind(sweep::kCalibratePrefix, 0) == 0) {
      calib::CalibrationOptions o;
      sweep::set_calibration_option(o, key.substr(std::string(sweep::kCalibratePrefix).size()),
                                    text);
    } else {
      scene::load_scene(s.base, {key + "=" + text});
    }
  } catch (const core::InputError& e) {
    throw core::InputError(core::Where{s.file, line, section + "." + key},
                           "at " + text + ": " + e.what());
  }
}

void check_on_base(const DesignSpec& s, const Variable& v, const std::string& text) {
  check_on_base(s, v.key, v.line, "variables", text);
}

// set: KEY: value, each applied to every design and to the base it is compared with.
std::vector<FixedKey> read_fixed(const DesignSpec& s, const YAML::Node& node) {
  sweep::detail::check_mapping(node, s.file, "set");
  std::vector<FixedKey> out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    FixedKey k{it->first.Scalar(), it->first.Mark().line + 1, ""};
    const std::string key = "set." + k.key;
    if (k.key == "seed" || k.key.empty()) fail_at(it->first, s.file, key, "the seed is the file's");
    k.value = text_value(it->second, s.file, key);
    check_on_base(s, k.key, k.line, "set", k.value);
    out.push_back(std::move(k));
  }
  return out;
}

void read_choices(Variable& v, const YAML::Node& n, const std::string& file,
                  const std::string& key) {
  if (!n.IsSequence() || n.size() < 2) fail_at(n, file, key, "expected a list of 2 or more values");
  if (n.size() > kMaxChoices) fail_at(n, file, key, "more than 64 choices");
  for (const auto& c : n) {
    const std::string t = text_value(c, file, key);
    if (std::find(v.choices.begin(), v.choices.end(), t) != v.choices.end()) {
      fail_at(c, file, key, "'" + t + "' is given twice; keep one");
    }
    v.choices.push_back(t);
  }
  v.kind = VariableKind::kChoice;
  v.min = 0.0;
  v.max = static_cast<double>(v.choices.size() - 1);
}

void read_range(Variable& v, const YAML::Node& n, const std::string& file, const std::string& key) {
  for (const char* k : {"min", "max"}) {
    if (!n[k]) fail_at(n, file, key + "." + k, "required key is missing");
  }
  v.min = finite_number(n["min"], file, key + ".min");
  v.max = finite_number(n["max"], file, key + ".max");
  if (!(v.min < v.max)) {
    fail_at(n["max"], file, key,
            "the bounds are empty: min " + sweep::number_text(v.min) + " must be below max " +
                sweep::number_text(v.max));
  }
  const bool integer =
      n["integer"] && sweep::detail::boolean_value(n["integer"], file, key + ".integer");
  if (integer && n["step"])
    fail_at(n["step"], file, key + ".step", "give integer or step, not both");
  if (integer) {
    if (std::floor(v.min) != v.min || std::floor(v.max) != v.max) {
      fail_at(n, file, key, "an integer variable takes whole-number bounds");
    }
    v.kind = VariableKind::kStepped;
    v.step = 1.0;
  } else if (n["step"]) {
    v.step = finite_number(n["step"], file, key + ".step");
    if (!(v.step > 0.0) || v.step > v.max - v.min) {
      fail_at(n["step"], file, key + ".step", "must be above 0 and at most max - min");
    }
    v.kind = VariableKind::kStepped;
  }
}

std::vector<Variable> read_variables(const DesignSpec& s, const YAML::Node& node) {
  sweep::detail::check_mapping(node, s.file, "variables");
  if (node.size() == 0) fail_at(node, s.file, "variables", "is empty: give at least one key");
  if (node.size() > kMaxVariables) fail_at(node, s.file, "variables", "more than 16 variables");
  std::vector<Variable> out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    Variable v;
    v.key = it->first.Scalar();
    v.line = it->first.Mark().line + 1;
    const std::string key = "variables." + v.key;
    if (v.key == "seed" || v.key.empty()) fail_at(it->first, s.file, key, "the seed is the file's");
    only_keys(it->second, s.file, key, {"min", "max", "step", "integer", "choices"});
    if (it->second["choices"]) {
      if (it->second.size() != 1) fail_at(it->second, s.file, key, "choices stand alone");
      read_choices(v, it->second["choices"], s.file, key + ".choices");
      for (const auto& c : v.choices) check_on_base(s, v, c);
    } else {
      read_range(v, it->second, s.file, key);
      check_on_base(s, v, sweep::number_text(v.min));
      check_on_base(s, v, sweep::number_text(v.max));
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<Constraint> read_constraints(const DesignSpec& s, const YAML::Node& node) {
  sweep::detail::check_mapping(node, s.file, "constraints");
  std::vector<Constraint> out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = "constraints." + it->first.Scalar();
    Constraint c;
    c.quantity = quantity_of(it->first, it->first.Scalar(), s.file, key);
    c.line = it->first.Mark().line + 1;
    only_keys(it->second, s.file, key, {"min", "max"});
    if (it->second["min"]) c.min = finite_number(it->second["min"], s.file, key + ".min");
    if (it->second["max"]) c.max = finite_number(it->second["max"], s.file, key + ".max");
    if (!c.min && !c.max) fail_at(it->second, s.file, key, "give min, max or both");
    if (c.min && c.max && !(*c.min < *c.max)) {
      fail_at(it->second, s.file, key, "the bounds are empty: min must be below max");
    }
    out.push_back(c);
  }
  return out;
}

// minimize: [a, b]: two different quantities, whatever they are; the front is their trade-off,
// so a weight that would fold one into the other is refused.
void read_two_objectives(const DesignSpec& s, const YAML::Node& n, ObjectiveSpec& o) {
  const YAML::Node m = n["minimize"];
  const std::string key = "objective.minimize";
  if (m.size() != 2) {
    fail_at(m, s.file, key,
            "a front takes two objectives, not " + std::to_string(m.size()) +
                " (name one, or two in a list)");
  }
  o.quantity = quantity_of(m[0], text_value(m[0], s.file, key), s.file, key);
  const std::string second = text_value(m[1], s.file, key);
  o.second = quantity_of(m[1], second, s.file, key);
  if (*o.second == o.quantity) {
    fail_at(m[1], s.file, key, "'" + second + "' is named twice: a front needs two quantities");
  }
  if (n["time_on_rig_weight_pct_per_s"]) {
    fail_at(n["time_on_rig_weight_pct_per_s"], s.file, "objective.time_on_rig_weight_pct_per_s",
            "a weight folds a second objective into one; with two, the front is the trade-off");
  }
  if (n["front_points"]) {
    o.front_points = static_cast<std::size_t>(
        sweep::detail::whole_number(n["front_points"], s.file, "objective.front_points", 2, 64));
  }
}

ObjectiveSpec read_objective(const DesignSpec& s, const YAML::Node& n) {
  only_keys(n, s.file, "objective", {"minimize", "time_on_rig_weight_pct_per_s", "front_points"});
  if (!n["minimize"]) fail_at(n, s.file, "objective.minimize", "required key is missing");
  ObjectiveSpec o;
  o.line = n["minimize"].Mark().line + 1;
  if (n["minimize"].IsSequence()) {
    read_two_objectives(s, n, o);
    return o;
  }
  if (n["front_points"]) {
    fail_at(n["front_points"], s.file, "objective.front_points",
            "is for two objectives (minimize: [a, b])");
  }
  const std::string name = text_value(n["minimize"], s.file, "objective.minimize");
  o.quantity = quantity_of(n["minimize"], name, s.file, "objective.minimize");
  if (o.quantity != Quantity::kCombinedUncertaintyPct &&
      o.quantity != Quantity::kExpectedRmsErrorPct) {
    fail_at(n["minimize"], s.file, "objective.minimize",
            "the objective is Kc's uncertainty: combined_uncertainty_pct or "
            "expected_rms_error_pct (constrain '" +
                name + "' instead, or name two for their front)");
  }
  if (n["time_on_rig_weight_pct_per_s"]) {
    const auto& w = n["time_on_rig_weight_pct_per_s"];
    o.time_weight_pct_per_s = finite_number(w, s.file, "objective.time_on_rig_weight_pct_per_s");
    if (o.time_weight_pct_per_s < 0.0) {
      fail_at(w, s.file, "objective.time_on_rig_weight_pct_per_s", "must be 0 or more");
    }
  }
  return o;
}

Algorithm read_algorithm(const DesignSpec& s, const YAML::Node& parent, const std::string& which) {
  const std::string key = "search." + which;
  if (!parent[which]) fail_at(parent, s.file, key, "required key is missing");
  const YAML::Node n = parent[which];
  only_keys(n, s.file, key, {"algorithm", "evaluations"});
  for (const char* k : {"algorithm", "evaluations"}) {
    if (!n[k]) fail_at(n, s.file, key + "." + k, "required key is missing");
  }
  Algorithm a;
  a.name = text_value(n["algorithm"], s.file, key + ".algorithm");
  a.line = n["algorithm"].Mark().line + 1;
  if (const std::string why = algorithm_problem(a.name, which == "global"); !why.empty()) {
    fail_at(n["algorithm"], s.file, key + ".algorithm", why);
  }
  a.evaluations = static_cast<int>(sweep::detail::whole_number(
      n["evaluations"], s.file, key + ".evaluations", 1, kMaxEvaluations));
  return a;
}

void read_confirm(DesignSpec& s, const YAML::Node& n) {
  only_keys(n, s.file, "confirm", {"top", "seeds"});
  if (n["top"]) {
    s.top = static_cast<std::size_t>(
        sweep::detail::whole_number(n["top"], s.file, "confirm.top", 1, 20));
  }
  if (n["seeds"]) {
    s.seeds = static_cast<std::size_t>(
        sweep::detail::whole_number(n["seeds"], s.file, "confirm.seeds", 2, kMaxSeeds));
  }
}

DesignSpec read_design_node(const YAML::Node& root, const std::string& path,
                            const std::filesystem::path& folder) {
  DesignSpec s;
  s.file = path;
  only_keys(root, path, "",
            {"design", "base", "seed", "reference", "variables", "constraints", "objective",
             "search", "confirm", "set"});
  sweep::detail::read_named_header(root, path, "design", s.name, s.description);
  s.base = sweep::detail::base_scene_path(root, path, folder);
  const scene::Scene scene = scene::load_scene(s.base);
  const auto channels = sweep::calibrated_channels(scene);
  if (channels.empty()) fail_at(root["base"], path, "base", "the scene has no gyro to calibrate");
  s.channel = channels.front();
  if (root["reference"]) {
    const std::string ref = text_value(root["reference"], path, "reference");
    if (ref != "pot" && ref != "encoder") {
      fail_at(root["reference"], path, "reference", "'" + ref + "' is not pot or encoder");
    }
    s.encoder_reference = ref == "encoder";
    if (s.encoder_reference && !scene.sensors.encoder) {
      fail_at(root["reference"], path, "reference",
              "the base scene has no encoder (its sensors.encoder section)");
    }
  }
  s.seed = root["seed"] ? static_cast<std::uint64_t>(
                              sweep::detail::whole_number(root["seed"], path, "seed", 0, kMaxSeed))
                        : scene.seed;
  if (root["set"]) s.fixed = read_fixed(s, root["set"]);
  if (!root["variables"]) fail_at(root, path, "variables", "required key is missing");
  s.variables = read_variables(s, root["variables"]);
  for (const auto& v : s.variables) {
    for (const auto& k : s.fixed) {
      if (k.key == v.key) {
        throw core::InputError(core::Where{s.file, v.line, "variables." + v.key},
                               "also under set (line " + std::to_string(k.line) + "): keep one");
      }
    }
  }
  if (root["constraints"]) s.constraints = read_constraints(s, root["constraints"]);
  if (!root["objective"]) fail_at(root, path, "objective", "required key is missing");
  s.objective = read_objective(s, root["objective"]);
  if (!root["search"]) fail_at(root, path, "search", "required key is missing");
  only_keys(root["search"], path, "search", {"global", "local"});
  s.global = read_algorithm(s, root["search"], "global");
  s.local = read_algorithm(s, root["search"], "local");
  if (root["confirm"]) read_confirm(s, root["confirm"]);
  return s;
}

}  // namespace

DesignSpec read_design_file(const std::string& path) {
  return read_design_node(sweep::detail::load_yaml_mapping(path, "the design file"), path,
                          std::filesystem::path(path).parent_path());
}

DesignSpec read_design_text(const std::string& text, const std::string& name,
                            const std::filesystem::path& folder) {
  if (text.size() > core::kMaxSmallFileBytes) {
    throw core::InputError(core::Where{name, 0, ""}, "a design of over 1 MiB of text");
  }
  return read_design_node(sweep::detail::parse_yaml_mapping(text, name, "the design"), name,
                          folder);
}

}  // namespace gyrorig::design
