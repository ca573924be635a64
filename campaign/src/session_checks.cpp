#include "session_checks.hpp"

#include <fmt/format.h>

#include <set>

#include "gyrorig/core/file_name.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/sweep/yaml_checks.hpp"

namespace gyrorig::campaign::detail {

namespace fs = std::filesystem;
namespace d = sweep::detail;
using d::fail_at;

namespace {

std::vector<sim::RateStep> read_steps(const YAML::Node& list, const std::string& file,
                                      const std::string& key) {
  if (!list.IsSequence() || list.size() == 0) fail_at(list, file, key, "expected a list of steps");
  if (list.size() > kMaxSteps) {
    fail_at(list, file, key, fmt::format("{} steps; at most {}", list.size(), kMaxSteps));
  }
  std::vector<sim::RateStep> steps;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string k = fmt::format("{}[{}]", key, i);
    const YAML::Node n = list[i];
    d::only_keys(n, file, k, {"rate_dps", "ramp_s", "dwell_s"});
    if (!n["rate_dps"]) fail_at(n, file, k + ".rate_dps", "required key is missing");
    sim::RateStep s;
    s.rate_dps = d::finite_number(n["rate_dps"], file, k + ".rate_dps");
    if (n["ramp_s"]) s.ramp_s = d::finite_number(n["ramp_s"], file, k + ".ramp_s");
    if (n["dwell_s"]) s.dwell_s = d::finite_number(n["dwell_s"], file, k + ".dwell_s");
    if (!(s.ramp_s > 0.0)) fail_at(n["ramp_s"], file, k + ".ramp_s", "must be above 0 s");
    if (!(s.dwell_s > 0.0)) fail_at(n["dwell_s"], file, k + ".dwell_s", "must be above 0 s");
    steps.push_back(s);
  }
  return steps;
}

std::vector<double> read_releases(const YAML::Node& list, const std::string& file,
                                  const std::string& key) {
  if (!list.IsSequence() || list.size() == 0) {
    fail_at(list, file, key, "expected a list of release angles in degrees");
  }
  if (list.size() > kMaxReleases) {
    fail_at(list, file, key, fmt::format("{} angles; at most {}", list.size(), kMaxReleases));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(d::finite_number(list[i], file, fmt::format("{}[{}]", key, i)));
  }
  return out;
}

// What a rig's keys mean on the other rig is nothing: refused, so a typo is not silently lost.
void refuse_other_rigs_keys(const YAML::Node& n, const std::string& file, const std::string& key,
                            Rig rig) {
  const std::set<std::string> table_only = {"mounting", "steps", "turns", "turn_rate_dps",
                                            "turn_ramp_s"};
  for (const auto& k : rig == Rig::kPendulum ? table_only : std::set<std::string>{"release_deg"}) {
    if (n[k]) {
      fail_at(n[k], file, key + "." + k,
              std::string("is a key of the ") +
                  (rig == Rig::kPendulum ? "rate table's sessions; a pendulum's mounting is "
                                           "its scene's (rig.imu), give that scene with `scene:`"
                                         : "pendulum's sessions"));
    }
  }
}

// The steps a trial runs must leave each a stable window after the scene's settle margins;
// checked here to name the campaign file's line, before the scene's reader would name its own.
void check_stable_windows(const YAML::Node& n, const std::string& file, const std::string& key,
                          const Session& s, const sim::RateTableSpec& t) {
  if (!s.steps) return;  // the scene's own steps passed its reader's check
  for (std::size_t i = 0; i < s.steps->size(); ++i) {
    const double dwell = (*s.steps)[i].dwell_s;
    if (dwell > 2.0 * t.settle_s) continue;
    const YAML::Node step = n["steps"][i];
    fail_at(step["dwell_s"] ? step["dwell_s"] : step, file,
            fmt::format("{}.steps[{}].dwell_s", key, i),
            fmt::format("{:g} s is too short for the step's stable window: the scene drops "
                        "rig.settle_s = {:g} s at each end of a dwell, so it must be above {:g} s",
                        dwell, t.settle_s, 2.0 * t.settle_s));
  }
}

// Position mode's keys, each refused with its line; `turns` and `steps` are either-or.
void read_turns(const YAML::Node& n, const std::string& file, const std::string& key, Session& s) {
  if (n["turns"]) {
    if (n["steps"]) {
      fail_at(n["turns"], file, key + ".turns",
              "give either steps (rate mode) or turns (position mode), not both");
    }
    s.turns = static_cast<int>(d::whole_number(n["turns"], file, key + ".turns", 1, kMaxTurns));
  }
  const auto positive = [&](const char* name, double max) {
    const double v = d::finite_number(n[name], file, key + "." + name);
    if (!(v > 0.0) || v > max) {
      fail_at(n[name], file, key + "." + name,
              fmt::format("must be above 0 and at most {:g}", max));
    }
    return v;
  };
  // The scene's own bounds (sim/rate_table_spec.hpp).
  if (n["turn_rate_dps"]) s.turn_rate_dps = positive("turn_rate_dps", 5000.0);
  if (n["turn_ramp_s"]) s.turn_ramp_s = positive("turn_ramp_s", 600.0);
}

// A session in position mode (its `turns`, or a position-mode scene and no steps given) must
// turn more than its two ramps cover; a rate-mode session takes no turn keys.
void check_turns(const YAML::Node& n, const std::string& file, const std::string& key, Session& s,
                 const sim::RateTableSpec& t) {
  if (!s.turns && !s.steps && t.steps.empty()) s.turns = t.turns;
  if (!s.turns) {
    for (const char* k : {"turn_rate_dps", "turn_ramp_s"}) {
      if (n[k]) {
        fail_at(n[k], file, key + "." + k,
                "is a key of position mode; give the session `turns` (whole turns each way)");
      }
    }
    return;
  }
  const double rate = s.turn_rate_dps.value_or(t.turn_rate_dps);
  const double ramp = s.turn_ramp_s.value_or(t.turn_ramp_s);
  if (360.0 * *s.turns > rate * ramp) return;
  const YAML::Node at = n["turns"] ? n["turns"] : n;
  fail_at(at, file, key + ".turns",
          fmt::format("{} turns ({:g}°) are no longer than their two ramps cover ({:g}° at "
                      "turn_rate_dps {:g} and turn_ramp_s {:g}): give more turns or a shorter ramp",
                      *s.turns, 360.0 * *s.turns, rate * ramp, rate, ramp));
}

Rig read_rig(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n["rig"]) fail_at(n, file, key + ".rig", "required key is missing (rate_table or pendulum)");
  const std::string r = d::text_value(n["rig"], file, key + ".rig");
  if (r == "rate_table") return Rig::kRateTable;
  if (r == "pendulum") return Rig::kPendulum;
  fail_at(n["rig"], file, key + ".rig", "'" + r + "' is not a rig (rate_table or pendulum)");
}

sim::TableAxis read_mounting(const YAML::Node& n, const std::string& file, const std::string& key) {
  const std::string m = d::text_value(n, file, key);
  for (const auto& [axis, text] : enum_names(sim::TableAxis{})) {
    if (m == text) return axis;
  }
  fail_at(n, file, key, "'" + m + "' is not a mounting (x, y, z, -x, -y or -z)");
}

// The scene as its file has it decides the rig and the default mounting; then the session is
// applied to it. Either refused names the session.
void load_session_scene(const YAML::Node& n, const std::string& file, const std::string& key,
                        Session& s) {
  try {
    scene::LoadOptions options;
    options.allow_unlogged_table_axis = true;
    const scene::Scene plain = scene::load_scene(s.scene, {}, options);
    if ((s.rig == Rig::kRateTable) != plain.table.has_value()) {
      fail_at(
          n["rig"], file, key + ".rig",
          fmt::format("the scene {} is a {}, not a {}; give a {} scene with `scene:`", s.scene,
                      plain.table ? "rate table" : "pendulum", to_string(s.rig), to_string(s.rig)));
    }
    if (plain.table && !n["mounting"]) s.mounting = plain.table->sensitive_axis;
    if (plain.table) {
      check_stable_windows(n, file, key, s, *plain.table);
      check_turns(n, file, key, s, *plain.table);
    }
    s.loaded = session_scene(s, 0);
  } catch (const core::InputError& e) {
    if (e.where().file == file) throw;
    fail_at(n, file, key, "the session's scene is refused: " + std::string(e.what()));
  }
}

}  // namespace

Session read_session(const YAML::Node& n, const std::string& key, const CampaignSpec& spec,
                     const fs::path& folder) {
  const std::string& file = spec.file;
  d::only_keys(n, file, key,
               {"name", "rig", "scene", "repeats", "mounting", "steps", "turns", "turn_rate_dps",
                "turn_ramp_s", "release_deg"});
  Session s;
  s.line = n.Mark().line + 1;
  if (!n["name"]) fail_at(n, file, key + ".name", "required key is missing");
  s.name = d::text_value(n["name"], file, key + ".name");
  if (const std::string why = core::plain_file_name_problem(s.name); !why.empty()) {
    fail_at(n["name"], file, key + ".name", "'" + core::cut(s.name) + "' " + why);
  }
  s.rig = read_rig(n, file, key);
  refuse_other_rigs_keys(n, file, key, s.rig);
  s.scene = spec.base;
  if (n["scene"]) {
    const fs::path p = d::text_value(n["scene"], file, key + ".scene");
    s.scene = (p.is_absolute() ? p : folder / p).string();
    if (!fs::is_regular_file(s.scene)) {
      fail_at(n["scene"], file, key + ".scene", "no scene file " + s.scene);
    }
  }
  s.repeats = spec.repeats;
  if (n["repeats"]) {
    s.repeats = static_cast<std::size_t>(
        d::whole_number(n["repeats"], file, key + ".repeats", 1, kMaxRepeats));
  }
  if (n["steps"]) s.steps = read_steps(n["steps"], file, key + ".steps");
  if (s.rig == Rig::kRateTable) read_turns(n, file, key, s);
  if (n["release_deg"]) s.release_deg = read_releases(n["release_deg"], file, key + ".release_deg");
  if (n["mounting"]) s.mounting = read_mounting(n["mounting"], file, key + ".mounting");
  load_session_scene(n, file, key, s);
  if (s.rig == Rig::kPendulum && s.release_deg.empty()) {
    s.release_deg = {s.loaded.trial.release_deg};
  }
  return s;
}

void check_matrix_observable(const YAML::Node& sessions, const CampaignSpec& spec) {
  std::set<int> axes;
  for (const auto& s : spec.sessions) {
    // A position-mode session gives its gyro's position scale only (run_campaign.hpp).
    if (s.rig == Rig::kRateTable && !s.position_mode())
      axes.insert(sim::table_axis_index(s.mounting));
  }
  if (axes.size() < 2 || axes.size() == 3) return;
  std::string given, missing;
  for (int a = 0; a < 3; ++a) {
    std::string& to = axes.count(a) ? given : missing;
    to += std::string(to.empty() ? "" : " and ") + "xyz"[a];
  }
  fail_at(sessions, spec.file, "sessions",
          "the table's mountings turn the board about its " + given +
              " axes only, so the misalignment matrix cannot be determined: the board's " +
              missing +
              " axis is unobservable (no session has it along the table's axis); add "
              "a session with mounting " +
              missing.substr(0, 1) + " or -" + missing.substr(0, 1) +
              ", or keep to one axis (either sign)");
}

}  // namespace gyrorig::campaign::detail
