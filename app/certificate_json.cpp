// certificate.json (app/campaign_json.hpp; docs/campaigns.md).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "campaign_json.hpp"
#include "gyrorig/core/version.hpp"

namespace gyrorig::app {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const campaign::Session* first_of(const campaign::CampaignSpec& spec, campaign::Rig rig) {
  for (const auto& s : spec.sessions) {
    if (s.rig == rig) return &s;
  }
  return nullptr;
}

json device_json(const campaign::CampaignSpec& spec) {
  const sensors::BoardSpec& b = spec.sessions.front().loaded.sensors.board;
  json axes = json::array();
  for (const auto& a : b.gyro.axes) {
    if (!a.logged) continue;
    axes.push_back({{"channel", b.name + "_gyro_" + a.output},
                    {"axis", std::string(1, "xyz"[a.sense_axis])},
                    {"nominal_scale_V_per_dps", a.nominal_scale_V_per_dps},
                    {"nominal_zero_rate_V", a.nominal_zero_rate_V},
                    {"full_scale_dps", a.full_scale_dps}});
  }
  return {{"board", b.name}, {"gyro", b.gyro.part}, {"axes", axes}};
}

// The campaign's `calibrate:` options as given; a value JSON reads (true, 3.5) keeps its type.
json calibrate_json(const campaign::CampaignSpec& spec) {
  json j = json::object();
  for (const auto& [name, text] : spec.calibrate_given) {
    const json v = json::parse(text, nullptr, false);
    j[name] = v.is_discarded() ? json(text) : v;
  }
  return j;
}

json procedure_json(const campaign::CampaignSpec& spec) {
  const scene::Scene& sc = spec.sessions.front().loaded;
  json sessions = json::array();
  for (const auto& s : spec.sessions) {
    json j = {{"name", s.name}, {"rig", campaign::to_string(s.rig)}, {"repeats", s.repeats}};
    if (s.rig == campaign::Rig::kRateTable) {
      for (const auto& [axis, text] : enum_names(s.mounting)) {
        if (axis == s.mounting) j["mounting"] = text;
      }
      const sim::RateTableSpec& t = *s.loaded.table;
      if (s.position_mode()) {
        j["turns"] = t.turns;
        j["turn_rate_dps"] = t.turn_rate_dps;
        j["turn_ramp_s"] = t.turn_ramp_s;
      } else {
        json rates = json::array();
        for (const auto& st : t.steps) rates.push_back(st.rate_dps);
        j["rates_dps"] = rates;
        j["dwell_s"] = t.steps.front().dwell_s;
        j["settle_s"] = t.settle_s;
      }
    } else {
      j["scene"] = fs::path(s.scene).filename().string();
      j["release_deg"] = s.release_deg;
    }
    sessions.push_back(j);
  }
  json j = {{"campaign", spec.name},
            {"description", spec.description},
            {"seed", spec.seed},
            {"sessions", sessions},
            {"conditions",
             {{"board_temperature_C", sc.sensors.board.temperature_C},
              {"temperature_ramp_C_per_s", sc.sensors.board.temperature_ramp_C_per_s},
              {"supply_V", sc.sensors.board.supply_V},
              {"logger_sample_rate_Hz", sc.sensors.logger.sample_rate_Hz},
              {"adc_bits", sc.sensors.logger.adc_bits}}},
            {"software", std::string("gyrorig ") + core::kVersion}};
  // Each rig's method only where the campaign has a session of it.
  bool steps = false, turns = false;
  for (const auto& s : spec.sessions) {
    steps = steps || (s.rig == campaign::Rig::kRateTable && !s.position_mode());
    turns = turns || s.position_mode();
  }
  if (steps) {
    j["rate_table_method"] =
        "IEEE Std 952 rate-transfer test: the mean output over each step's stable window, "
        "the least-squares line over the ± rates (scale factor and bias), the cubic over "
        "them in the gyro's own rate (its zero-rate scale, the nonlinearity as its largest "
        "departure from its line in ppm of full-scale output) and the lines over each "
        "sign's rates (the asymmetry (K+ - K-) / K)";
  }
  if (turns) {
    j["rate_table_position_method"] =
        "the position method: the output's integral over N whole turns out and back against "
        "360 N degrees (scale factor and bias from the two moves), free of the table's rate "
        "error; the rate-step figures are not made from these sessions";
  }
  if (first_of(spec, campaign::Rig::kPendulum)) {
    j["pendulum_method"] = "the compound pendulum's estimators (Tee et al.'s included)";
    j["pendulum_calibrate"] = calibrate_json(spec);
  }
  return j;
}

json reference_json(const campaign::CampaignSpec& spec) {
  json j = json::object();
  if (const auto* s = first_of(spec, campaign::Rig::kRateTable)) {
    const sim::RateTableSpec& t = *s->loaded.table;
    j["rate_table"] = {
        {"quantity", "the table's commanded rate"},
        {"rate_stability_ppm", t.rate_stability_ppm},
        {"rate_ripple_ppm", t.rate_ripple_ppm},
        {"axis_tilt_deg", t.axis_tilt_deg},
        {"wobble_deg", t.wobble_deg},
        {"traceability",
         fmt::format("the commanded rates, against the table's stated rate stability of {:g} "
                     "ppm rms; the table's own rate calibration is the link to the SI second",
                     t.rate_stability_ppm)}};
  }
  if (const auto* s = first_of(spec, campaign::Rig::kPendulum)) {
    const sensors::SuiteSpec& su = s->loaded.sensors;
    j["pendulum"] = {
        {"quantity", "the pendulum's angle from its potentiometer, differentiated"},
        {"pot_linearity_pct", su.potentiometer.linearity_pct},
        {"pot_static_angles_deg", {su.pot_static.angle_min_deg, su.pot_static.angle_max_deg}},
        {"pot_static_trials", su.pot_static.trials},
        {"protractor_setting_std_deg", su.pot_static.angle_setting_std_deg},
        {"traceability", "the potentiometer's static calibration against a protractor"}};
  }
  return j;
}

// The polynomial's figures (campaign/trial_figures.hpp), where the trials have them.
void own_axis_results(const campaign::TableFigures& c, json& j) {
  if (c.nonlinearity_ppm_fs.count == 0) return;
  j["zero_rate_scale_V_per_dps"] = combined_json(c.zero_rate_scale_V_per_dps);
  j["nonlinearity_ppm_fs"] = combined_json(c.nonlinearity_ppm_fs);
  j["asymmetry_ppm"] = combined_json(c.asymmetry_ppm);
  j["polynomial_degree"] = campaign::kCampaignPolynomialDegree;
  if (c.angle_random_walk_deg_per_rth.count == 0) return;
  j["angle_random_walk_deg_per_rth"] = combined_json(c.angle_random_walk_deg_per_rth);
  j["bias_instability_dps"] = combined_json(c.bias_instability_dps);
  // The Allan curve's floor inside a rest of a few seconds is rarely reached: then the figure
  // is what the rest bounds, not the floor itself.
  j["bias_instability_dps"]["floor_reached_in_rests"] = c.bias_floors_reached;
  j["bias_instability_dps"]["upper_bound"] = c.bias_floors_reached == 0;
}

json table_results(const campaign::CampaignSpec& spec, const campaign::GyroFigures& g) {
  json j;
  if (!g.combined.trials.empty()) {
    const campaign::TableFigures& c = g.combined;
    j["scale_factor_V_per_dps"] = combined_json(c.scale_V_per_dps);
    j["bias_V"] = combined_json(c.bias_V);
    own_axis_results(c, j);
    j["repeatability_ppm"] = {{"value", c.repeatability_ppm()}, {"dof", c.repeat_V_per_dps.dof}};
    json per = json::array();
    for (std::size_t k = 0; k < g.own_sessions.size(); ++k) {
      const campaign::TableFigures& f = g.per_session[k];
      json e = {{"session", spec.sessions[g.own_sessions[k]].name},
                {"scale_factor_V_per_dps", combined_json(f.scale_V_per_dps)},
                {"bias_V", combined_json(f.bias_V)},
                {"repeatability_ppm", f.repeatability_ppm()}};
      own_axis_results(f, e);
      per.push_back(e);
    }
    j["per_session"] = per;
  }
  if (g.position_scale_V_per_dps.count > 0) {
    j["position_scale_V_per_dps"] = combined_json(g.position_scale_V_per_dps);
    json names = json::array();
    for (std::size_t s : g.position_sessions) names.push_back(spec.sessions[s].name);
    j["position_scale_V_per_dps"]["sessions"] = names;
  }
  json cross = json::array();
  for (const auto& x : g.cross_axis) {
    json e = {{"session", spec.sessions[x.session].name},
              {"slope_V_per_dps", combined_json(x.slope_V_per_dps)}};
    if (!g.combined.trials.empty()) {
      e["relative_to_scale"] = x.slope_V_per_dps.value / g.combined.scale_V_per_dps.value;
    }
    cross.push_back(e);
  }
  j["cross_axis"] = cross;
  return j;
}

json against_truth(const campaign::CampaignSpec& spec, const campaign::CampaignFigures& f) {
  json j = {{"note", "a simulated campaign: each figure beside its as-built value"}};
  for (const auto& g : f.table) {
    json e;
    if (!g.combined.trials.empty()) {
      const campaign::TableFigures& c = g.combined;
      e["scale_factor_V_per_dps"] = holds_json(c.scale_V_per_dps.value, c.truth_scale_V_per_dps,
                                               c.scale_V_per_dps.expanded());
      e["scale_factor_error_ppm"] = 1e6 * (c.scale_V_per_dps.value / c.truth_scale_V_per_dps - 1.0);
      e["bias_V"] = holds_json(c.bias_V.value, c.truth_zero_rate_V, c.bias_V.expanded());
      const auto against = [](const campaign::Combined& v, double truth) {
        return holds_json(v.value, truth, v.expanded());
      };
      if (c.nonlinearity_ppm_fs.count > 0) {
        e["zero_rate_scale_V_per_dps"] =
            against(c.zero_rate_scale_V_per_dps, c.truth_zero_rate_scale_V_per_dps);
        e["nonlinearity_ppm_fs"] = against(c.nonlinearity_ppm_fs, c.truth_nonlinearity_ppm_fs);
        e["asymmetry_ppm"] = against(c.asymmetry_ppm, c.truth_asymmetry_ppm);
      }
      if (c.angle_random_walk_deg_per_rth.count > 0) {
        e["angle_random_walk_deg_per_rth"] =
            against(c.angle_random_walk_deg_per_rth, c.truth_angle_random_walk_deg_per_rth);
        // The gyro's own ARW beside what the logger records of it (folded band, ADC).
        const double logged = c.truth_angle_random_walk_as_logged_deg_per_rth;
        auto& arw = e["angle_random_walk_deg_per_rth"];
        arw["as_logged"] = logged;
        arw["interval_holds_as_logged"] =
            std::abs(c.angle_random_walk_deg_per_rth.value - logged) <=
            c.angle_random_walk_deg_per_rth.expanded();
        e["bias_instability_dps"] = against(c.bias_instability_dps, c.truth_bias_instability_dps);
        // No rest reached the floor: the figure claims only a bound (the 5 s rests' lowest
        // Allan point still holds white noise), so what it promises is the truth at or below
        // value + U, beside the interval's plain test.
        if (c.bias_floors_reached == 0) {
          auto& bi = e["bias_instability_dps"];
          bi["upper_bound"] = true;
          bi["bound_holds"] = c.truth_bias_instability_dps <=
                              c.bias_instability_dps.value + c.bias_instability_dps.expanded();
        }
      }
    }
    if (g.position_scale_V_per_dps.count > 0) {
      e["position_scale_V_per_dps"] =
          holds_json(g.position_scale_V_per_dps.value, g.truth_position_scale_V_per_dps,
                     g.position_scale_V_per_dps.expanded());
    }
    json cross = json::array();
    for (const auto& x : g.cross_axis) {
      json h = holds_json(x.slope_V_per_dps.value, x.truth_slope_V_per_dps,
                          x.slope_V_per_dps.expanded());
      h["session"] = spec.sessions[x.session].name;
      cross.push_back(h);
    }
    e["cross_axis"] = cross;
    j["rate_table"][g.channel] = e;
  }
  if (!f.table.empty()) j["misalignment"] = misalignment_truth_json(f.misalignment);
  for (const auto& p : f.pendulum) {
    j["pendulum"][p.channel][p.method] =
        holds_json(p.combined.value, p.truth_scale_V_per_dps, p.combined.expanded());
  }
  return j;
}

json pendulum_results(const campaign::CampaignSpec& spec, const campaign::CampaignFigures& f) {
  json j = json::object();
  for (const auto& p : f.pendulum) {
    json per = json::array();
    for (std::size_t k = 0; k < p.sessions.size(); ++k) {
      per.push_back({{"session", spec.sessions[p.sessions[k]].name},
                     {"kc_V_per_dps", combined_json(p.per_session[k])}});
    }
    j[p.channel][p.method] = {{"kc_V_per_dps", combined_json(p.combined)}, {"per_session", per}};
  }
  return j;
}

}  // namespace

json certificate_json(const campaign::CampaignSpec& spec, const campaign::CampaignFigures& f,
                      const std::vector<std::string>& figure_files) {
  json results = json::object();
  for (const auto& g : f.table) results[g.channel] = table_results(spec, g);
  const json mis = f.table.empty() ? json{{"misalignment", {{"status", "no table sessions"}}},
                                          {"g_sensitivity", {{"status", "no table sessions"}}}}
                                   : misalignment_results_json(f.misalignment);
  return {{"format", kCertificateFormat},
          {"device", device_json(spec)},
          {"procedure", procedure_json(spec)},
          {"reference", reference_json(spec)},
          {"results",
           {{"rate_table", results},
            {"pendulum", pendulum_results(spec, f)},
            {"misalignment", mis["misalignment"]},
            {"g_sensitivity", mis["g_sensitivity"]},
            {"noise",
             {{"status", f.table.empty()
                             ? "no table sessions"
                             : "per gyro axis under rate_table (angle_random_walk_deg_per_rth, "
                               "bias_instability_dps), from each own-axis trial's first rest"}}}}},
          {"against_truth", against_truth(spec, f)},
          {"figures", figure_files}};
}

}  // namespace gyrorig::app
