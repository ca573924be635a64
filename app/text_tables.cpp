#include "text_tables.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "gyrorig/io/output_unit.hpp"

namespace gyrorig::app {

using nlohmann::json;

namespace {

double get(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return std::nan("");
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : std::nan("");
}

// Columns padded to their widest cell, the first at least 24 characters wide.
std::string text_table(const std::string& title, const std::vector<std::string>& names,
                       const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width(names.size() + 1, 0);
  width[0] = 24;
  for (std::size_t c = 0; c < names.size(); ++c) width[c + 1] = names[c].size();
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  std::string out = title + "\n";
  std::string header = fmt::format("{:<{}}", "", width[0]);
  for (std::size_t c = 0; c < names.size(); ++c)
    header += fmt::format("  {:<{}}", names[c], width[c + 1]);
  out += header + "\n";
  for (const auto& r : rows) {
    std::string line = fmt::format("{:<{}}", r[0], width[0]);
    for (std::size_t c = 1; c < r.size(); ++c) line += fmt::format("  {:<{}}", r[c], width[c]);
    out += line + "\n";
  }
  return out;
}

// How a scale factor is shown: an analog gyro's in mV/(deg/s), a digital gyro's as it is,
// (deg/s)/(deg/s) (calibration.json's output_unit).
struct Shown {
  std::string unit;         // "V" or "dps": the calibration's output unit
  std::string scale_label;  // the tables' titles
  double factor = 1e3;
  int decimals = 4;
  std::string key(const char* key_V) const { return io::key_in_unit(key_V, unit); }
};

Shown shown_of(const json& cal) {
  const std::string unit = io::output_unit_of(cal);
  if (unit == "dps") return {unit, "(deg/s)/(deg/s)", 1.0, 6};
  return {unit, "mV/(deg/s)", 1e3, 4};
}

std::string mv(double v, const Shown& s) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v * s.factor, s.decimals) : "-";
}

std::string cell_estimate(const json& e, const Shown& s) {
  const double v = get(e, {"value"});
  if (!std::isfinite(v)) return "-";
  const json& ci = e["ci95"];
  const double lo = ci[0].is_number() ? ci[0].get<double>() : std::nan("");
  const double hi = ci[1].is_number() ? ci[1].get<double>() : std::nan("");
  return fmt::format("{} [{}, {}]", mv(v, s), mv(lo, s), mv(hi, s));
}

// ZB with its 95 % half-width: an analog gyro's in V (the half-width in mV), a digital
// gyro's in deg/s.
std::string zero_bias_cell(const json& g, const Shown& s) {
  const double v = get(g, {s.key("zero_bias_V").c_str(), "value"});
  const double se = get(g, {s.key("zero_bias_V").c_str(), "std_error"});
  if (s.unit == "dps") return fmt::format("{:.4f} +- {:.4f} deg/s", v, 1.959964 * se);
  std::string out = fmt::format("{:.5f} +- {:.3f} mV", v, 1.959964 * se * 1e3);
  const double nom = get(g, {"specification", "nominal_zero_rate_V"});
  if (std::isfinite(nom)) out += fmt::format(" (nom. {:.2f})", nom);
  return out;
}

}  // namespace

std::string format_table1(const json& cal) {
  const Shown shown = shown_of(cal);
  const std::string scale_key = shown.key("scale_V_per_dps");
  std::vector<std::string> names;
  for (const auto& [name, g] : cal.at("gyros").items()) names.push_back(name);
  std::vector<std::vector<std::string>> rows;
  auto row = [&](const std::string& label, auto cell) {
    std::vector<std::string> r{label};
    for (const auto& n : names) r.push_back(cell(cal["gyros"][n]));
    rows.push_back(r);
  };
  row("gyro", [](const json& g) { return g.value("column", std::string()); });
  row("part", [](const json& g) { return g["specification"].value("part", std::string()); });
  row("specification", [&](const json& g) {
    const double nom = get(g, {"specification", shown.key("nominal_scale_V_per_dps").c_str()});
    const double tol = get(g, {"specification", "scale_tolerance_pct"});
    if (!std::isfinite(nom)) return std::string("-");
    return std::isfinite(tol) ? fmt::format("{} +- {:g} %", mv(nom, shown), tol) : mv(nom, shown);
  });
  const std::pair<const char*, const char*> methods[] = {
      {"histogram_mode", "histogram mode (paper)"},   {"least_squares", "least squares"},
      {"total_least_squares", "total least squares"}, {"integrated", "integrated"},
      {"anharmonic", "anharmonic (no reference)"},    {"camera", "camera (optical angle)"}};
  for (const auto& [key, label] : methods) {
    const bool any = std::any_of(names.begin(), names.end(), [&, key = key](const auto& n) {
      return cal["gyros"][n][scale_key].contains(key);
    });
    if (!any) continue;  // the camera row only with --camera
    row(label, [&, key = key](const json& g) {
      return g[scale_key].contains(key) ? cell_estimate(g[scale_key][key], shown)
                                        : std::string("-");
    });
  }
  row(shown.unit == "dps" ? "zero bias ZB, deg/s" : "zero bias ZB, V",
      [&](const json& g) { return zero_bias_cell(g, shown); });
  row("gyro delay, ms",
      [](const json& g) { return fmt::format("{:.2f}", get(g, {"delay_s"}) * 1e3); });
  row("filter gain corr., %", [](const json& g) {
    return fmt::format("{:+.3f}", (get(g, {"output_filter", "gain_correction"}) - 1.0) * 100.0);
  });
  // The cubic's bend of the line, so a reader sees it whether or not it was corrected.
  row("bend (cubic), % of Kc", [](const json& g) {
    const bool applied = g.contains("nonlinearity") && g["nonlinearity"].value("applied", false);
    return fmt::format("{:+.3f} (t {:.1f}){}", get(g, {"nonlinearity", "line_slope_shift_pct"}),
                       get(g, {"nonlinearity", "cubic_t_value"}), applied ? ", corrected" : "");
  });
  row("polarity", [](const json& g) { return g.value("polarity", std::string()); });
  row("verdict", [](const json& g) {
    std::string v = g.value("verdict", std::string());
    for (auto& c : v) c = c == '_' ? ' ' : c;
    const double dev = get(g, {"verdict_detail", "scale_deviation_pct"});
    if (std::isfinite(dev)) v += fmt::format(" ({:+.1f} %)", dev);
    return v;
  });

  return text_table(
      "Table 1: scale factor Kc in " + shown.scale_label + " with 95 % intervals (cf. Tee et al.)",
      names, rows);
}

std::string format_budget_table(const json& cal) {
  const Shown shown = shown_of(cal);
  std::vector<std::string> names;
  for (const auto& [name, g] : cal.at("gyros").items()) {
    if (g.contains("uncertainty_budget")) names.push_back(name);
  }
  if (names.empty()) return "";
  const json& first = cal["gyros"][names.front()]["uncertainty_budget"];
  std::vector<std::vector<std::string>> rows;
  const auto lines = [&](const std::string& n) -> const json& {
    return cal["gyros"][n]["uncertainty_budget"]["lines"];
  };
  for (std::size_t i = 0; i < first["lines"].size(); ++i) {
    std::vector<std::string> r{first["lines"][i].value("source", std::string())};
    for (const auto& n : names) {
      const json& l = lines(n)[i];
      const double pct = get(l, {"contribution_pct"});
      r.push_back(l.value("distribution", std::string()) == "none" || !std::isfinite(pct)
                      ? "-"
                      : fmt::format("{:.4f} ({})", pct, l.value("type", std::string())));
    }
    rows.push_back(r);
  }
  const auto total = [&](const char* label, auto cell) {
    std::vector<std::string> r{label};
    for (const auto& n : names) r.push_back(cell(cal["gyros"][n]["uncertainty_budget"]));
    rows.push_back(r);
  };
  total("combined u_c, %",
        [](const json& b) { return fmt::format("{:.4f}", get(b, {"combined_pct"})); });
  total("effective dof", [](const json& b) {
    const double v = get(b, {"dof_effective"});
    return std::isfinite(v) ? fmt::format("{:.0f}", v) : std::string("inf");
  });
  total("expanded U (95 %), %", [&](const json& b) {
    return fmt::format("{:.4f} (k {:.2f})",
                       100.0 * get(b, {shown.key("expanded_V_per_dps").c_str()}) /
                           std::abs(get(b, {shown.key("kc_V_per_dps").c_str()})),
                       get(b, {"coverage_factor"}));
  });
  total("dominant", [](const json& b) { return b.value("dominant", std::string()); });
  return text_table("Uncertainty budget of the least-squares Kc, % of Kc (GUM; A/B: type)", names,
                    rows);
}

std::string format_references_table(const json& cal) {
  const Shown shown = shown_of(cal);
  const std::string kc_key = shown.key("kc_V_per_dps");
  std::vector<std::string> names;
  for (const auto& [name, g] : cal.at("gyros").items()) {
    if (g.contains("all_references")) names.push_back(name);
  }
  if (names.empty()) return "";
  const auto of = [&](const std::string& n) -> const json& {
    return cal["gyros"][n]["all_references"];
  };
  std::vector<std::vector<std::string>> rows;
  // The reference rows by the first gyro that has them (an absent combination has none).
  const json* first = nullptr;
  for (const auto& n : names) {
    if (!first && of(n).contains("references")) first = &of(n)["references"];
  }
  for (std::size_t i = 0; first && i < first->size(); ++i) {
    std::vector<std::string> r{(*first)[i].value("reference", std::string()) + " (weight)"};
    for (const auto& n : names) {
      const json& c = of(n);
      if (!c.contains("references") || c["references"].size() <= i) {
        r.push_back("-");
        continue;
      }
      const json& ref = c["references"][i];
      r.push_back(
          fmt::format("{} ({:.3f})", mv(get(ref, {kc_key.c_str()}), shown), get(ref, {"weight"})));
    }
    rows.push_back(r);
  }
  std::vector<std::string> all{"all at once"}, en{"E_n (|E_n| > 1: disagree)"};
  for (const auto& n : names) {
    const json& c = of(n);
    if (c.contains("absent_reason")) {
      all.push_back("- (" + c.value("absent_reason", std::string()) + ")");
      en.push_back("-");
      continue;
    }
    all.push_back(cell_estimate(c[kc_key], shown));
    std::string e;
    for (const auto& a : c["agreement"]) {
      e += fmt::format("{}{:+.2f}{}", e.empty() ? "" : ", ", get(a, {"normalized_error"}),
                       a.value("disagree", false) ? " DISAGREE" : "");
    }
    en.push_back(e);
  }
  rows.push_back(all);
  rows.push_back(en);
  return text_table("Every reference at once: least-squares Kc, " + shown.scale_label +
                        ", GLS over the shared and own uncertainty parts",
                    names, rows);
}

}  // namespace gyrorig::app
