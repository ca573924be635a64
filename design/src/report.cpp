#include "gyrorig/design/report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "gyrorig/sweep/number_text.hpp"
#include "gyrorig/sweep/results.hpp"

namespace gyrorig::design {

namespace {

using nlohmann::ordered_json;

// A finite number, or null (JSON has no NaN).
ordered_json number(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(); }

ordered_json variables_of(const DesignSpec& s, const Evaluation& e) {
  ordered_json v = ordered_json::object();
  for (std::size_t i = 0; i < e.values.size(); ++i) v[s.variables[i].key] = e.values[i];
  return v;
}

ordered_json quantities_of(const Evaluation& e) {
  ordered_json q = ordered_json::object();
  for (std::size_t i = 0; i < kQuantities; ++i) q[quantity_names()[i]] = number(e.q[i]);
  q["bias_pct"] = number(e.bias_pct);
  return q;
}

ordered_json budget_of(const Evaluation& e) {
  ordered_json lines = ordered_json::array();
  const double kc = std::abs(e.budget.kc_V_per_dps);
  for (const auto& l : e.budget.lines) {
    lines.push_back(
        {{"source", l.source},
         {"contribution_pct", number(kc > 0 ? 100.0 * l.contribution_V_per_dps / kc : NAN)}});
  }
  return {{"dominant", e.budget.dominant}, {"lines", lines}};
}

ordered_json margins_of(const DesignSpec& s, const Evaluation& e) {
  ordered_json m = ordered_json::object();
  for (std::size_t c = 0; c < s.constraints.size(); ++c) {
    const Constraint& k = s.constraints[c];
    m[to_string(k.quantity)] = {{"value", number(e.quantity(k.quantity))},
                                {"min", k.min ? number(*k.min) : ordered_json()},
                                {"max", k.max ? number(*k.max) : ordered_json()},
                                {"margin", number(e.margins.empty() ? NAN : e.margins[c])}};
  }
  return m;
}

ordered_json confirmation_of(const DesignResult& r, const Confirmation& c) {
  const Evaluation& e = r.evaluations[c.evaluation];
  return {{"variables", variables_of(r.spec, e)},
          {"objective", number(e.objective)},
          {"predicted",
           {{"sd_pct", number(c.predicted_sd_pct)},
            {"spread_pct", number(c.predicted_spread_pct)},
            {"rms_pct", number(c.predicted_rms_pct)},
            {"bias_pct", number(e.bias_pct)}}},
          {"measured",
           {{"seeds", c.measured.seeds},
            {"ok", c.measured.ok},
            {"mean_err_pct", number(c.measured.mean_err_pct)},
            {"sd_pct", number(c.measured.sd_pct)},
            {"rms_pct", number(c.measured.rms_pct)}}},
          {"sd_deviation", number(c.sd_deviation())},
          {"spread_deviation", number(c.spread_deviation())},
          {"rms_deviation", number(c.rms_deviation())}};
}

ordered_json objective_of(const DesignSpec& s) {
  const ObjectiveSpec& o = s.objective;
  if (!o.second) {
    return {{"minimize", to_string(o.quantity)},
            {"time_on_rig_weight_pct_per_s", o.time_weight_pct_per_s}};
  }
  return {{"minimize", {to_string(o.quantity), to_string(*o.second)}},
          {"front_points", o.front_points}};
}

ordered_json scans_of(const DesignResult& r) {
  ordered_json scans = ordered_json::array();
  for (const auto& sc : r.scans) {
    scans.push_back({{"minimized", to_string(sc.minimised)},
                     {"bound_max", sc.bound ? number(*sc.bound) : ordered_json()},
                     {"best_evaluation", sc.best},
                     {"found", sc.found},
                     {"global_result", sc.search.global_result},
                     {"local_result", sc.search.local_result},
                     {"evaluations", sc.search.evaluations}});
  }
  return scans;
}

// Each front design's variables and both objectives, the lowest first objective first.
ordered_json front_of(const DesignResult& r) {
  ordered_json front = ordered_json::array();
  for (std::size_t i : r.front) {
    const Evaluation& e = r.evaluations[i];
    ordered_json objectives = ordered_json::object();
    for (Quantity q : {r.spec.objective.quantity, *r.spec.objective.second})
      objectives[to_string(q)] = number(e.quantity(q));
    front.push_back({{"evaluation", i},
                     {"variables", variables_of(r.spec, e)},
                     {"objectives", objectives},
                     {"bias_pct", number(e.bias_pct)}});
  }
  return front;
}

}  // namespace

std::string design_json(const DesignResult& r) {
  const DesignSpec& s = r.spec;
  const Evaluation& best = r.evaluations[r.optimum];
  ordered_json j;
  j["format"] = "gyrorig-design/1";
  j["design"] = {{"name", s.name},
                 {"description", s.description},
                 {"seed", s.seed},
                 {"channel", s.channel},
                 {"reference", s.encoder_reference ? "encoder" : "pot"}};
  j["objective"] = objective_of(s);
  j["search"] = {{"global", s.global.name},
                 {"local", s.local.name},
                 {"global_result", r.search.global_result},
                 {"local_result", r.search.local_result},
                 {"search_evaluations", r.search.evaluations},
                 {"evaluations", r.evaluations.size()},
                 {"simulations", r.simulations}};
  if (s.objective.second) j["search"]["scans"] = scans_of(r);
  ordered_json sens = ordered_json::object();
  for (std::size_t i = 0; i < s.variables.size(); ++i)
    sens[s.variables[i].key] = number(r.sensitivity[i]);
  ordered_json opt = confirmation_of(r, r.confirmed.front());
  opt["quantities"] = quantities_of(best);
  opt["constraint_margins"] = margins_of(s, best);
  opt["sensitivity_per_unit"] = sens;
  opt["budget"] = budget_of(best);
  j["optimum"] = opt;
  ordered_json confirmed = ordered_json::array();
  for (const auto& c : r.confirmed) confirmed.push_back(confirmation_of(r, c));
  j["confirmed"] = confirmed;
  if (s.objective.second) j["pareto_front"] = front_of(r);
  ordered_json base = confirmation_of(r, r.base);
  base["budget"] = budget_of(r.evaluations[r.base.evaluation]);
  j["base"] = base;
  j["rms_improvement"] = number(r.base.measured.rms_pct / r.confirmed.front().measured.rms_pct);
  return j.dump(2) + "\n";
}

std::string design_csv(const DesignResult& r) {
  const DesignSpec& s = r.spec;
  // Appended piece by piece: g++ 12 warns (-Wrestrict) on chains of temporaries here.
  std::string out = "index,phase";
  const auto cell = [&out](const std::string& text) {
    out += ',';
    out += text;
  };
  for (const auto& v : s.variables) cell(sweep::csv_field(v.key));
  for (const char* c : {"status", "feasible", "objective"}) cell(c);
  for (const auto& n : quantity_names()) cell(n);
  for (const char* c : {"bias_pct", "violation", "reason"}) cell(c);
  const bool two = s.objective.second.has_value();
  if (two) cell("pareto_front");
  out += '\n';
  const std::vector<bool> on_front =
      two ? non_dominated(r.evaluations, s.objective.quantity, *s.objective.second)
          : std::vector<bool>();
  for (const auto& e : r.evaluations) {
    out += std::to_string(e.index);
    cell(e.phase);
    for (std::size_t i = 0; i < s.variables.size(); ++i) {
      cell(i < e.values.size() ? sweep::csv_field(e.values[i]) : std::string("base"));
    }
    cell(e.ok ? "ok" : "failed");
    cell(e.feasible ? "1" : "0");
    cell(e.ok ? sweep::number_text(e.objective) : std::string());
    for (double q : e.q) cell(std::isfinite(q) ? sweep::number_text(q) : std::string());
    cell(sweep::number_text(e.bias_pct));
    cell(sweep::number_text(e.violation));
    cell(sweep::csv_field(e.reason));
    if (two) cell(on_front[e.index] ? "1" : "0");
    out += '\n';
  }
  return out;
}

}  // namespace gyrorig::design
