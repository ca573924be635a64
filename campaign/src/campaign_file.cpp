#include "gyrorig/campaign/campaign_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "gyrorig/core/file_name.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/sweep/calibration_keys.hpp"
#include "gyrorig/sweep/yaml_checks.hpp"
#include "session_checks.hpp"

namespace gyrorig::campaign {

namespace fs = std::filesystem;
using sweep::detail::fail_at;

const char* to_string(Rig rig) { return rig == Rig::kPendulum ? "pendulum" : "rate_table"; }

std::size_t CampaignSpec::trials() const {
  std::size_t n = 0;
  for (const auto& s : sessions) n += s.repeats * s.releases();
  return n;
}

std::vector<std::string> Session::overrides(std::size_t release) const {
  std::vector<std::string> out;
  if (rig == Rig::kPendulum) {
    if (!release_deg.empty())
      out.push_back(fmt::format("trial.release_deg={:.17g}", release_deg.at(release)));
    return out;
  }
  for (const auto& [axis, text] : enum_names(mounting)) {
    if (axis == mounting) out.push_back(std::string("rig.sensitive_axis=") + text);
  }
  if (steps) {
    std::string list;
    for (const auto& s : *steps) {
      list += fmt::format("{}{{rate_dps: {:.17g}, ramp_s: {:.17g}, dwell_s: {:.17g}}}",
                          list.empty() ? "" : ", ", s.rate_dps, s.ramp_s, s.dwell_s);
    }
    out.push_back("rig.steps=[" + list + "]");
  }
  if (turns) {
    out.push_back("rig.steps=[]");
    out.push_back(fmt::format("rig.turns={}", *turns));
  }
  if (turn_rate_dps) out.push_back(fmt::format("rig.turn_rate_dps={:.17g}", *turn_rate_dps));
  if (turn_ramp_s) out.push_back(fmt::format("rig.turn_ramp_s={:.17g}", *turn_ramp_s));
  return out;
}

scene::Scene session_scene(const Session& session, std::size_t release,
                           const std::vector<std::string>& more_overrides) {
  std::vector<std::string> o = session.overrides(release);
  o.insert(o.end(), more_overrides.begin(), more_overrides.end());
  scene::LoadOptions options;
  options.allow_unlogged_table_axis = true;
  return scene::load_scene(session.scene, o, options);
}

namespace {

void read_sessions(const YAML::Node& list, CampaignSpec& spec, const fs::path& folder) {
  const std::string& file = spec.file;
  if (!list) fail_at(list, file, "sessions", "required key is missing (the sessions to run)");
  if (!list.IsSequence() || list.size() == 0) {
    fail_at(list, file, "sessions", "expected a non-empty list of sessions");
  }
  if (list.size() > kMaxSessions) {
    fail_at(list, file, "sessions",
            fmt::format("{} sessions; at most {}", list.size(), kMaxSessions));
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Session s = detail::read_session(list[i], fmt::format("sessions[{}]", i), spec, folder);
    if (!names.insert(s.name).second) {
      fail_at(list[i]["name"], file, fmt::format("sessions[{}].name", i),
              "'" + s.name + "' is the name of an earlier session; give each session its own");
    }
    spec.sessions.push_back(std::move(s));
  }
  if (spec.trials() > kMaxTrials) {
    fail_at(list, file, "sessions",
            fmt::format("{} trials (sessions x repeats x release angles); at most {}",
                        spec.trials(), kMaxTrials));
  }
  detail::check_matrix_observable(list, spec);
}

// `calibrate:`, the pendulum sessions' calibration options by the names a sweep's
// `calibrate.` keys take; the table's IEEE estimate has none of them, so a campaign without
// a pendulum session refuses the block rather than ignore it.
void read_calibrate(const YAML::Node& node, CampaignSpec& spec) {
  namespace d = sweep::detail;
  const auto& names = sweep::calibration_option_names();
  d::only_keys(node, spec.file, "calibrate", std::set<std::string>(names.begin(), names.end()));
  bool pendulum = false;
  for (const auto& s : spec.sessions) pendulum = pendulum || s.rig == Rig::kPendulum;
  if (!pendulum) {
    fail_at(node, spec.file, "calibrate",
            "the options are the pendulum's estimators'; this campaign has no pendulum session");
  }
  for (const auto& name : names) {  // in the options' order, so the certificate's is fixed
    const YAML::Node v = node[name];
    if (!v) continue;
    const std::string key = "calibrate." + name;
    const std::string text = d::text_value(v, spec.file, key);
    try {
      sweep::set_calibration_option(spec.calibration, name, text);
    } catch (const core::InputError& e) {
      fail_at(v, spec.file, key, e.what());
    }
    spec.calibrate_given.emplace_back(name, text);
  }
}

}  // namespace

CampaignSpec read_campaign_file(const std::string& path) {
  namespace d = sweep::detail;
  CampaignSpec spec;
  spec.file = path;
  spec.text = core::read_input_file(path, core::kMaxSmallFileBytes, "give a campaign file");
  const YAML::Node root = d::parse_yaml_mapping(spec.text, path, "the campaign file");
  d::only_keys(root, path, "", {"campaign", "base", "seed", "repeats", "sessions", "calibrate"});
  d::read_named_header(root, path, "campaign", spec.name, spec.description);
  const fs::path folder = fs::path(path).parent_path();
  spec.base = d::base_scene_path(root, path, folder);
  if (root["seed"]) {
    spec.seed =
        static_cast<std::uint64_t>(d::whole_number(root["seed"], path, "seed", 0, INT64_MAX));
  }
  if (root["repeats"]) {
    spec.repeats =
        static_cast<std::size_t>(d::whole_number(root["repeats"], path, "repeats", 1, kMaxRepeats));
  }
  read_sessions(root["sessions"], spec, folder);
  if (root["calibrate"]) read_calibrate(root["calibrate"], spec);
  return spec;
}

}  // namespace gyrorig::campaign
