#include "campaign_json.hpp"

#include <filesystem>

#include "gyrorig/io/calibration_json.hpp"
#include "rate_table_stage.hpp"

namespace gyrorig::app {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string mounting_name(sim::TableAxis a) {
  for (const auto& [axis, text] : enum_names(a)) {
    if (axis == a) return text;
  }
  return "";
}

json session_json(const campaign::Session& s) {
  json j = {{"name", s.name},
            {"rig", campaign::to_string(s.rig)},
            {"scene", fs::path(s.scene).filename().string()},
            {"repeats", s.repeats},
            {"line", s.line}};
  if (s.rig == campaign::Rig::kPendulum) {
    j["release_deg"] = s.release_deg;
    return j;
  }
  j["mounting"] = mounting_name(s.mounting);
  if (s.position_mode()) {
    j["turns"] = s.loaded.table->turns;
    j["turn_rate_dps"] = s.loaded.table->turn_rate_dps;
    j["turn_ramp_s"] = s.loaded.table->turn_ramp_s;
    return j;
  }
  json rates = json::array();
  for (const auto& step : s.loaded.table->steps) rates.push_back(step.rate_dps);
  j["rates_dps"] = rates;
  return j;
}

json trial_gyros_json(const std::vector<campaign::TableGyroFit>& gyros) {
  json out = json::object();
  for (const auto& g : gyros) {
    json e = rate_steps_json(g.fit);
    e["axis"] = std::string(1, "xyz"[g.axis]);
    e["scale_V_per_dps"] = io::estimate_json(g.fit.scale_V_per_dps);
    e["bias_V"] = io::estimate_json(g.fit.bias_V);
    e["truth"] = {{"line_scale_V_per_dps", g.truth_line_scale_V_per_dps},
                  {"zero_rate_V", g.truth_zero_rate_V}};
    if (g.figures && g.truth_figures) {
      e["zero_rate_scale_V_per_dps"] = io::estimate_json(g.figures->zero_rate_scale_V_per_dps);
      e["nonlinearity_ppm_fs"] = io::estimate_json(g.figures->nonlinearity_ppm_fs);
      e["asymmetry_ppm"] = io::estimate_json(g.figures->asymmetry_ppm);
      e["truth"]["zero_rate_scale_V_per_dps"] = g.truth_figures->zero_rate_scale_V_per_dps;
      e["truth"]["nonlinearity_ppm_fs"] = g.truth_figures->nonlinearity_ppm_fs;
      e["truth"]["asymmetry_ppm"] = g.truth_figures->asymmetry_ppm;
    }
    out[g.channel] = e;
  }
  return out;
}

json pendulum_trial_json(const pipeline::TruthComparison& c) {
  json out = json::object();
  for (const auto& ch : c.channels) {
    json methods = json::object();
    for (const auto& m : ch.methods) {
      methods[m.method] = {{"scale_V_per_dps", m.scale_V_per_dps},
                           {"ci95", {m.ci95_lo_V_per_dps, m.ci95_hi_V_per_dps}},
                           {"covers", m.covers}};
    }
    out[ch.channel] = {{"truth_scale_V_per_dps", ch.truth_scale_V_per_dps},
                       {"zero_bias_V", ch.zero_bias_V},
                       {"truth_zero_bias_V", ch.truth_zero_bias_V},
                       {"methods", methods}};
  }
  return out;
}

}  // namespace

json combined_json(const campaign::Combined& c) {
  return {{"value", c.value},
          {"std_error", c.std_error()},
          {"std_error_from_fits", c.std_error_fit},
          {"std_error_from_spread", c.std_error_spread},
          {"expanded_uncertainty", c.expanded()},
          {"coverage_factor_k", c.coverage_factor()},
          {"estimates", c.count}};
}

json campaign_json(const campaign::CampaignSpec& spec,
                   const std::vector<campaign::TrialOutcome>& outcomes) {
  json sessions = json::array();
  for (const auto& s : spec.sessions) sessions.push_back(session_json(s));
  json trials = json::array();
  for (const auto& t : outcomes) {
    const campaign::Session& s = spec.sessions[t.id.session];
    json j = {{"index", t.id.index},
              {"session", s.name},
              {"repeat", t.id.repeat + 1},
              {"seeds", {{"scene", t.seeds.sensors}, {"calibration", t.seeds.calibration}}}};
    if (t.pendulum) {
      j["release_deg"] = s.release_deg.at(t.id.release);
      j["channels"] = pendulum_trial_json(*t.pendulum);
    } else if (t.turns) {
      const campaign::TurnGyroFit& g = *t.turns;
      j["gyros"][g.channel] = {
          {"axis", std::string(1, "xyz"[g.axis])},
          {"method", "turns"},
          {"scale_V_per_dps", io::estimate_json(g.fit.scale_V_per_dps)},
          {"bias_V", io::estimate_json(g.fit.bias_V)},
          {"integral_Vs", g.fit.integral_Vs},
          {"truth", {{"position_scale_V_per_dps", g.truth_position_scale_V_per_dps}}}};
    } else {
      j["gyros"] = trial_gyros_json(t.table);
    }
    trials.push_back(j);
  }
  return {{"format", kCampaignFormat},
          {"campaign",
           {{"file", fs::path(spec.file).filename().string()},
            {"name", spec.name},
            {"description", spec.description},
            {"base", fs::path(spec.base).filename().string()},
            {"seed", spec.seed},
            {"text", spec.text}}},
          {"sessions", sessions},
          {"trials", trials}};
}

}  // namespace gyrorig::app
