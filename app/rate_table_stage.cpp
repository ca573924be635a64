#include "rate_table_stage.hpp"

#include <fmt/format.h>

#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/io/formats.hpp"

namespace gyrorig::app {

using nlohmann::json;

namespace {

// A digital gyro's output is in deg/s, not V: every key that carries the output's unit says so.
std::string in_unit(const std::string& key, const std::string& unit) { return key + "_" + unit; }

}  // namespace

json rate_steps_json(const calib::RateStepFit& f, const std::string& unit) {
  json steps = json::array();
  for (const auto& s : f.steps) {
    steps.push_back({{"rate_dps", s.rate_dps},
                     {in_unit("mean", unit), s.mean_V},
                     {in_unit("std_error", unit), s.std_error_V},
                     {"samples", s.samples},
                     {"residual_ppm_fs", s.residual_ppm_fs}});
  }
  return {{"method", "rate_steps"},
          {in_unit("full_scale_output", unit), f.full_scale_output_V},
          {"max_residual_ppm_fs", f.max_residual_ppm_fs},
          {"steps", steps}};
}

namespace {

json turns_json(const calib::TurnsFit& f, const std::string& unit) {
  // residual_dof 0 (two moves): the interval is the rests' white noise alone, which does not
  // see the bias wander between the moves (docs/campaigns.md, "A real table's logs").
  return {{"method", "turns"},
          {in_unit("noise", unit), f.noise_V},
          {unit == "dps" ? "integral_deg" : "integral_Vs", f.integral_Vs},
          {"residual_dof", f.residual_dof}};
}

}  // namespace

json rate_table_calibration_json(const io::CalibrationSources& sources,
                                 const std::string& profile_file,
                                 const std::vector<pipeline::RateTableGyro>& gyros,
                                 const std::string& output_unit) {
  json j;
  j["format"] = io::kCalibrationFormat;
  j["rig"] = "rate_table";
  j["output_unit"] = output_unit;
  json inputs = {{"recording", sources.recording},
                 {"profile", profile_file},
                 {"units", sources.units},
                 {"rows", sources.rows}};
  if (sources.metadata) inputs["metadata"] = *sources.metadata;
  j["inputs"] = inputs;
  j["gyros"] = json::object();
  for (const auto& g : gyros) {
    const char* method = g.steps ? "rate_steps" : "turns";
    const calib::Estimate& scale = g.steps ? g.steps->scale_V_per_dps : g.turns->scale_V_per_dps;
    const calib::Estimate& bias = g.steps ? g.steps->bias_V : g.turns->bias_V;
    json e;
    e[scale_key(output_unit)] = {{method, io::estimate_json(scale)}};
    e[in_unit("zero_bias", output_unit)] = io::estimate_json(bias);
    e["polarity"] = core::to_string(g.verdict.polarity);
    e["verdict"] = core::to_string(g.verdict.verdict);
    e["verdict_reason"] = g.verdict.reason;
    e["rate_table"] =
        g.steps ? rate_steps_json(*g.steps, output_unit) : turns_json(*g.turns, output_unit);
    j["gyros"][g.name] = e;
  }
  j["figures"] = json::array();
  return j;
}

std::string scale_key(const std::string& output_unit) {
  return "scale_" + output_unit + "_per_dps";
}

std::string format_rate_table(const json& cal) {
  std::string out = "rate table calibration\n";
  const std::string unit = cal.value("output_unit", "V");
  const std::string scale_unit = unit == "dps" ? "(deg/s)/(deg/s)" : "V/(deg/s)";
  const std::string bias_unit = unit == "dps" ? "deg/s" : "V";
  for (const auto& [name, g] : cal["gyros"].items()) {
    const auto& rt = g["rate_table"];
    const std::string method = rt["method"];
    const auto& k = g[scale_key(unit)][method];
    out += fmt::format("  {}: {} {:.7g} {} +- {:.2g} (95 % [{:.7g}, {:.7g}]), bias {:.6g} {}", name,
                       method, k["value"].get<double>(), scale_unit, k["std_error"].get<double>(),
                       k["ci95"][0].get<double>(), k["ci95"][1].get<double>(),
                       g[in_unit("zero_bias", unit)]["value"].get<double>(), bias_unit);
    if (rt.contains("max_residual_ppm_fs")) {
      out += fmt::format(", largest residual {:.1f} ppm of full scale",
                         rt["max_residual_ppm_fs"].get<double>());
    }
    out += fmt::format("; {}\n", g["verdict"].get<std::string>());
  }
  return out;
}

}  // namespace gyrorig::app
