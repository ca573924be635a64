// certificate.json's misalignment matrix and g-sensitivity (app/campaign_json.hpp;
// docs/campaigns.md).
#include <cmath>

#include "campaign_json.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::app {

using nlohmann::json;

namespace {

const char* const kAxes[] = {"x", "y", "z"};

// k = 2, or Student's t at 95.45 % for an estimate of finite degrees of freedom (the
// g-sensitivity's, from a few repeats' bias spread), as combine.hpp's figures.
double coverage_factor(const calib::Estimate& e) { return campaign::coverage_factor_for(e.dof); }

json estimate_json(const calib::Estimate& e) {
  const double k = coverage_factor(e);
  return {{"value", e.value},
          {"std_error", e.std_error},
          {"expanded_uncertainty", k * e.std_error},
          {"coverage_factor_k", k}};
}

json not_determined(const campaign::MisalignmentFigures& m) {
  return {{"status", m.not_determined}};
}

}  // namespace

json holds_json(double value, double truth, double expanded) {
  return {{"value", value},
          {"as_built", truth},
          {"error", value - truth},
          {"expanded_uncertainty", expanded},
          {"interval_holds", std::abs(value - truth) <= expanded}};
}

json misalignment_results_json(const campaign::MisalignmentFigures& m) {
  if (!m.not_determined.empty())
    return {{"misalignment", not_determined(m)}, {"g_sensitivity", not_determined(m)}};
  json T = json::array(), angles = json::object(), g = json::object();
  for (const auto& c : m.channels) {
    json row = json::array(), row_u = json::array();
    for (int j = 0; j < 3; ++j) {
      row.push_back(c.T_row(j));
      row_u.push_back(2.0 * c.T_row_std_error(j));
      if (j == c.own_axis) continue;
      angles[c.name][std::string("toward_") + kAxes[j] + "_deg"] =
          estimate_json(c.misalignment_deg[std::size_t(j)]);
      if (const auto& s = c.g_sensitivity_dps_per_g[std::size_t(j)]) {
        g[c.name][std::string("along_") + kAxes[j] + "_dps_per_g"] = estimate_json(*s);
      }
    }
    if (const auto& s = c.g_sensitivity_dps_per_g[std::size_t(c.own_axis)]) {
      g[c.name][std::string("along_") + kAxes[c.own_axis] + "_dps_per_g"] = estimate_json(*s);
    }
    T.push_back({{"channel", c.name},
                 {"own_axis", kAxes[c.own_axis]},
                 {"row", row},
                 {"expanded_uncertainty", row_u},
                 {"chi_square", c.chi_square},
                 {"dof", c.dof}});
  }
  return {{"misalignment",
           {{"model", "V = K T omega + b, T's rows the channels' sensing directions (own 1)"},
            {"T", T},
            {"angles", angles}}},
          {"g_sensitivity", g}};
}

json misalignment_truth_json(const campaign::MisalignmentFigures& m) {
  json j = json::object();
  if (!m.not_determined.empty()) return j;
  for (std::size_t i = 0; i < m.channels.size(); ++i) {
    const auto& c = m.channels[i];
    for (int a = 0; a < 3; ++a) {
      const auto ax = std::size_t(a);
      if (a != c.own_axis) {
        const double truth_deg = std::atan(m.truth_T_row[i](a)) * core::kDegPerRad;
        j[c.name][std::string("misalignment_toward_") + kAxes[a] + "_deg"] = holds_json(
            c.misalignment_deg[ax].value, truth_deg, 2.0 * c.misalignment_deg[ax].std_error);
      }
      if (const auto& s = c.g_sensitivity_dps_per_g[ax]) {
        j[c.name][std::string("g_sensitivity_along_") + kAxes[a] + "_dps_per_g"] = holds_json(
            s->value, m.truth_g_sensitivity_dps_per_g[i][ax], coverage_factor(*s) * s->std_error);
      }
    }
  }
  return j;
}

}  // namespace gyrorig::app
