// certificate.html: certificate.json's sections as a self-contained page (io/html_report.hpp).
#include <fmt/format.h>

#include <filesystem>

#include "campaign_stage.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/io/html_report.hpp"

namespace gyrorig::app {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string num(const json& v, const char* f = "{:.7g}") {
  return v.is_number() ? fmt::format(fmt::runtime(f), v.get<double>()) : v.dump();
}

io::ReportSection device_section(const json& c) {
  io::ReportSection s{"Device", {}, {}, {}};
  const json& d = c["device"];
  s.paragraphs.push_back("Board " + d["board"].get<std::string>() + ", gyro " +
                         d["gyro"].get<std::string>() + ".");
  io::ReportTable t{
      "The gyro axes",
      {"channel", "axis", "nominal scale (V/(°/s))", "nominal zero rate (V)", "full scale (°/s)"},
      {},
      {},
      {2, 3, 4}};
  for (const auto& a : d["axes"]) {
    t.rows.push_back({a["channel"], a["axis"], num(a["nominal_scale_V_per_dps"]),
                      num(a["nominal_zero_rate_V"]), num(a["full_scale_dps"])});
  }
  s.tables.push_back(t);
  return s;
}

io::ReportSection procedure_section(const json& c) {
  const json& p = c["procedure"];
  io::ReportSection s{"Procedure and conditions", {}, {}, {}};
  if (p.contains("rate_table_method")) {
    s.paragraphs.push_back("Rate table: " + p["rate_table_method"].get<std::string>() + ".");
  }
  if (p.contains("rate_table_position_method")) {
    s.paragraphs.push_back(
        "Rate table, position mode: " + p["rate_table_position_method"].get<std::string>() + ".");
  }
  if (p.contains("pendulum_method")) {
    s.paragraphs.push_back("Pendulum: " + p["pendulum_method"].get<std::string>() + ".");
  }
  if (p.contains("pendulum_calibrate") && !p["pendulum_calibrate"].empty()) {
    std::string options;
    for (const auto& [name, value] : p["pendulum_calibrate"].items()) {
      options += (options.empty() ? "" : ", ") + name + " = " +
                 (value.is_string() ? value.get<std::string>() : value.dump());
    }
    s.paragraphs.push_back("Pendulum calibration options: " + options + ".");
  }
  const json& k = p["conditions"];
  s.paragraphs.push_back(fmt::format(
      "Conditions: board at {} °C (ramp {} °C/s), supply {} V, logger {} Hz, {}-bit ADC.",
      num(k["board_temperature_C"]), num(k["temperature_ramp_C_per_s"]), num(k["supply_V"]),
      num(k["logger_sample_rate_Hz"]), num(k["adc_bits"])));
  io::ReportTable t{
      "Sessions",
      {"session", "rig", "mounting or scene", "repeats", "rates (°/s) or release angles (°)"},
      {},
      {},
      {3}};
  for (const auto& e : p["sessions"]) {
    const bool table = e["rig"] == "rate_table";
    std::string list;
    if (e.contains("turns")) {
      list = std::to_string(e["turns"].get<int>()) + " turns each way at ±" +
             num(e["turn_rate_dps"], "{:g}");
    } else {
      for (const auto& v : table ? e["rates_dps"] : e["release_deg"]) {
        list += (list.empty() ? "" : ", ") + num(v, "{:g}");
      }
    }
    t.rows.push_back({e["name"], e["rig"], table ? e["mounting"] : e["scene"],
                      std::to_string(e["repeats"].get<int>()), list});
  }
  s.tables.push_back(t);
  return s;
}

io::ReportSection reference_section(const json& c) {
  io::ReportSection s{"Reference and traceability", {}, {}, {}};
  for (const auto& [rig, r] : c["reference"].items()) {
    s.paragraphs.push_back(rig + ": " + r["quantity"].get<std::string>() + "; " +
                           r["traceability"].get<std::string>() + ".");
  }
  return s;
}

std::vector<std::string> row(const std::string& a, const std::string& b, const json& e,
                             const char* f = "{:.7g}") {
  return {a,
          b,
          num(e["value"], f),
          num(e["expanded_uncertainty"], "{:.2g}"),
          num(e["coverage_factor_k"], "{:.3g}"),
          std::to_string(e["estimates"].get<int>())};
}

std::string with_u(const json& e, const char* f) {
  return num(e["value"], f) + " ± " + num(e["expanded_uncertainty"], "{:.2g}");
}

// The misalignment angles and the g-sensitivity per channel, when determined.
void misalignment_tables(const json& results, io::ReportSection& s) {
  const json& m = results["misalignment"];
  if (!m.contains("angles")) return;
  io::ReportTable t{
      "Misalignment toward each other axis (°) and g-sensitivity ((°/s)/g), "
      "U at 95.45 % (k = 2, or Student's t for the g-sensitivity of a few repeats' biases)",
      {"gyro", "figure", "value ± U"},
      {},
      {},
      {2}};
  for (const auto& [ch, a] : m["angles"].items()) {
    for (const auto& [k, e] : a.items()) t.rows.push_back({ch, k, with_u(e, "{:.4f}")});
  }
  for (const auto& [ch, a] : results["g_sensitivity"].items()) {
    for (const auto& [k, e] : a.items()) t.rows.push_back({ch, k, with_u(e, "{:.4f}")});
  }
  s.tables.push_back(t);
}

io::ReportSection results_section(const json& c) {
  io::ReportSection s{"Results", {}, {}, {}};
  io::ReportTable t{
      "Rate table, per gyro axis (expanded uncertainty U at 95.45 %: k = 2, or Student's t where a "
      "few trials' spread sets it)",
      {"gyro", "figure", "value", "U (95.45 %)", "k", "estimates"},
      {},
      {},
      {2, 3, 4, 5}};
  for (const auto& [ch, g] : c["results"]["rate_table"].items()) {
    if (g.contains("scale_factor_V_per_dps")) {
      t.rows.push_back(row(ch, "scale factor (V/(°/s))", g["scale_factor_V_per_dps"]));
      t.rows.push_back(row(ch, "bias (V)", g["bias_V"]));
      if (g.contains("nonlinearity_ppm_fs")) {
        t.rows.push_back(row(ch, "zero-rate scale c₁ (V/(°/s))", g["zero_rate_scale_V_per_dps"]));
        t.rows.push_back(
            row(ch, "nonlinearity, the cubic's (ppm FS)", g["nonlinearity_ppm_fs"], "{:.0f}"));
        t.rows.push_back(row(ch, "asymmetry (K₊ − K₋)/K (ppm)", g["asymmetry_ppm"], "{:.0f}"));
      }
      if (g.contains("angle_random_walk_deg_per_rth")) {
        t.rows.push_back(
            row(ch, "angle random walk (°/√h)", g["angle_random_walk_deg_per_rth"], "{:.3g}"));
        const bool bound = g["bias_instability_dps"]["upper_bound"].get<bool>();
        t.rows.push_back(row(ch,
                             bound ? "bias instability (°/s), an upper bound: no floor in the rests"
                                   : "bias instability (°/s)",
                             g["bias_instability_dps"], "{:.3g}"));
      }
      t.rows.push_back({ch, "repeatability (ppm, 1σ)",
                        num(g["repeatability_ppm"]["value"], "{:.1f}"), "–", "–",
                        std::to_string(g["repeatability_ppm"]["dof"].get<int>()) + " dof"});
    }
    if (g.contains("position_scale_V_per_dps")) {
      t.rows.push_back(
          row(ch, "position method's scale factor (V/(°/s))", g["position_scale_V_per_dps"]));
    }
    for (const auto& x : g["cross_axis"]) {
      t.rows.push_back(row(ch,
                           "cross-axis slope in " + x["session"].get<std::string>() + " (V/(°/s))",
                           x["slope_V_per_dps"], "{:.4g}"));
    }
  }
  if (!t.rows.empty()) s.tables.push_back(t);
  io::ReportTable p{"Pendulum, Kc per method (V/(°/s), U at 95.45 %)",
                    {"gyro", "method", "Kc", "U (95.45 %)", "k", "estimates"},
                    {},
                    {},
                    {2, 3, 4, 5}};
  for (const auto& [ch, methods] : c["results"]["pendulum"].items()) {
    for (const auto& [m, e] : methods.items()) p.rows.push_back(row(ch, m, e["kc_V_per_dps"]));
  }
  if (!p.rows.empty()) s.tables.push_back(p);
  misalignment_tables(c["results"], s);
  for (const char* k : {"misalignment", "g_sensitivity", "noise"}) {
    const json& r = c["results"][k];
    if (!r.contains("status")) continue;
    s.paragraphs.push_back(std::string(k) + ": " + r["status"].get<std::string>() +
                           (r.contains("note") ? " (" + r["note"].get<std::string>() + ")." : "."));
  }
  return s;
}

io::ReportSection truth_section(const json& c) {
  io::ReportSection s{"Against the truth", {c["against_truth"]["note"].get<std::string>()}, {}, {}};
  io::ReportTable t{"Each figure beside its as-built value",
                    {"gyro", "figure", "value", "as built", "U (95.45 %)", "interval holds it"},
                    {},
                    {},
                    {2, 3, 4}};
  const auto add = [&](const std::string& ch, const std::string& what, const json& e) {
    std::string holds = e["interval_holds"].get<bool>() ? "yes" : "no";
    if (e.value("upper_bound", false)) {
      holds += e["bound_holds"].get<bool>() ? "; as the upper bound it is, yes"
                                            : "; as the upper bound it is, no";
    }
    t.rows.push_back({ch, what, num(e["value"]), num(e["as_built"]),
                      num(e["expanded_uncertainty"], "{:.2g}"), holds});
  };
  // Bound here: a temporary's items() would dangle in the loop.
  const json table = c["against_truth"].value("rate_table", json::object());
  const json pendulum = c["against_truth"].value("pendulum", json::object());
  for (const auto& [ch, g] : table.items()) {
    for (const char* k : {"scale_factor_V_per_dps", "bias_V", "zero_rate_scale_V_per_dps",
                          "nonlinearity_ppm_fs", "asymmetry_ppm", "angle_random_walk_deg_per_rth",
                          "bias_instability_dps", "position_scale_V_per_dps"}) {
      if (g.contains(k)) add(ch, k, g[k]);
    }
    // The ARW as the logger records it (its band folded, the ADC's rounding) beside the gyro's.
    if (g.contains("angle_random_walk_deg_per_rth") &&
        g["angle_random_walk_deg_per_rth"].contains("as_logged")) {
      const json& a = g["angle_random_walk_deg_per_rth"];
      t.rows.push_back({ch, "angle_random_walk_deg_per_rth, as logged", num(a["value"]),
                        num(a["as_logged"]), num(a["expanded_uncertainty"], "{:.2g}"),
                        a["interval_holds_as_logged"].get<bool>() ? "yes" : "no"});
    }
    for (const auto& x : g["cross_axis"])
      add(ch, "cross-axis " + x["session"].get<std::string>(), x);
  }
  const json mis = c["against_truth"].value("misalignment", json::object());
  for (const auto& [ch, ms] : mis.items()) {
    for (const auto& [k, e] : ms.items()) add(ch, k, e);
  }
  for (const auto& [ch, ms] : pendulum.items()) {
    for (const auto& [m, e] : ms.items()) add(ch, "Kc " + m, e);
  }
  s.tables.push_back(t);
  return s;
}

}  // namespace

std::string certificate_html(const json& c, const fs::path& dir) {
  io::Report r;
  r.title = "Calibration certificate: " + c["procedure"]["campaign"].get<std::string>();
  r.facts = {{"device", c["device"]["board"].get<std::string>() + " (" +
                            c["device"]["gyro"].get<std::string>() + ")"},
             {"software", c["procedure"]["software"].get<std::string>()},
             {"seed", std::to_string(c["procedure"]["seed"].get<std::uint64_t>())}};
  r.sections = {device_section(c), procedure_section(c), reference_section(c), results_section(c)};
  io::ReportSection figs{"Figures", {}, {}, {}};
  for (const auto& f : c["figures"]) {
    const std::string name = f.get<std::string>();
    figs.images.push_back(
        {name, core::read_input_file(dir / name, core::kMaxSmallFileBytes * 16, "a figure"), 0});
  }
  if (!figs.images.empty()) r.sections.push_back(figs);
  r.sections.push_back(truth_section(c));
  return io::report_html(r);
}

}  // namespace gyrorig::app
