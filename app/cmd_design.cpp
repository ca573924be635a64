// gyrorig design: the rig design advisor (design/advisor.hpp). Reads and checks the design
// file, searches the model's prediction with the file's NLopt algorithms, confirms the best
// designs by Monte Carlo on common seeds and publishes DIR/design.json, DIR/design.csv, the
// profile figure and DIR/report.html at once, or nothing.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "commands.hpp"
#include "figures_design.hpp"
#include "gyrorig/core/version.hpp"
#include "gyrorig/design/report.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/csv.hpp"
#include "gyrorig/io/html_report.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "progress.hpp"
#include "publish.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;

namespace {

struct DesignArgs {
  std::string file, out;
  int threads = 0;
  bool no_figures = false;
};

std::string pct(double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v) : "-"; }

// One row per confirmed design and the base: predicted against measured.
std::vector<std::vector<std::string>> confirmed_rows(const design::DesignResult& r) {
  std::vector<std::vector<std::string>> rows;
  const auto row = [&](const std::string& name, const design::Confirmation& c) {
    std::string values;
    for (const auto& v : r.evaluations[c.evaluation].values)
      values += (values.empty() ? "" : " ") + v;
    rows.push_back({name, values.empty() ? "(as written)" : values, pct(c.predicted_sd_pct),
                    pct(c.predicted_spread_pct), pct(c.measured.sd_pct), pct(c.predicted_rms_pct),
                    pct(c.measured.rms_pct),
                    fmt::format("{}/{}", c.measured.ok, c.measured.seeds)});
  };
  for (std::size_t i = 0; i < r.confirmed.size(); ++i) row(std::to_string(i + 1), r.confirmed[i]);
  row("base", r.base);
  return rows;
}

const std::vector<std::string>& confirmed_header() {
  static const std::vector<std::string> h = {
      "rank",          "values",          "predicted u_c %", "predicted spread %",
      "measured sd %", "predicted rms %", "measured rms %",  "seeds ok"};
  return h;
}

std::string summary_text(const design::DesignResult& r) {
  const auto& best = r.confirmed.front();
  const std::string front =
      r.spec.objective.second
          ? fmt::format("the front of {} against {}: {} designs; its lowest {} is the ",
                        design::to_string(r.spec.objective.quantity),
                        design::to_string(*r.spec.objective.second), r.front.size(),
                        design::to_string(r.spec.objective.quantity))
          : std::string();
  return front + fmt::format(
                     "optimum: predicted {} {} % (u_c {} %), measured rms {} % over {} seeds; the "
                     "base scene "
                     "as written: measured rms {} % ({}x the optimum's); the optimum's budget is "
                     "dominated by "
                     "{}",
                     design::to_string(r.spec.objective.quantity),
                     pct(r.evaluations[best.evaluation].objective), pct(best.predicted_sd_pct),
                     pct(best.measured.rms_pct), best.measured.seeds, pct(r.base.measured.rms_pct),
                     fmt::format("{:.2f}", r.base.measured.rms_pct / best.measured.rms_pct),
                     r.evaluations[best.evaluation].budget.dominant);
}

// With two objectives: the front, the lowest first objective first.
io::ReportTable front_table(const design::DesignResult& r) {
  const design::Quantity a = r.spec.objective.quantity, b = *r.spec.objective.second;
  io::ReportTable t;
  t.caption = "The Pareto front (predicted): no feasible design evaluated is lower in both";
  t.header = {"point"};
  for (const auto& v : r.spec.variables) t.header.push_back(v.key);
  t.header.push_back(design::to_string(a));
  t.header.push_back(design::to_string(b));
  t.numeric_columns = {t.header.size() - 2, t.header.size() - 1};
  for (std::size_t k = 0; k < r.front.size(); ++k) {
    const auto& e = r.evaluations[r.front[k]];
    std::vector<std::string> row = {std::to_string(k + 1)};
    row.insert(row.end(), e.values.begin(), e.values.end());
    row.push_back(fmt::format("{:.6g}", e.quantity(a)));
    row.push_back(fmt::format("{:.6g}", e.quantity(b)));
    t.rows.push_back(std::move(row));
  }
  return t;
}

void write_report(const fs::path& dir, const design::DesignResult& r,
                  const std::vector<fs::path>& figures) {
  io::Report rep;
  rep.title = "gyrorig design " + r.spec.name;
  rep.facts = {{"description", r.spec.description},
               {"design file", fs::path(r.spec.file).filename().string()},
               {"base scene", fs::path(r.spec.base).filename().string()},
               {"search", fmt::format("{} then {}, {} evaluations, {} rig designs simulated",
                                      r.spec.global.name, r.spec.local.name, r.evaluations.size(),
                                      r.simulations)},
               {"seed", std::to_string(r.spec.seed)},
               {"gyrorig", core::kVersion}};
  io::ReportTable t{
      "Predicted (the budget of the design's recording) against measured (Monte Carlo on "
      "common seeds): the least-squares Kc's error against the truth",
      confirmed_header(),
      confirmed_rows(r),
      {0},
      {2, 3, 4, 5, 6}};
  rep.sections.push_back({"Designs", {summary_text(r)}, {t}, {}});
  if (r.spec.objective.second) {
    rep.sections.push_back({"Pareto front",
                            {"Scanned by minimising the first objective under bounds on the "
                             "second (docs/design.md); the confirmed designs above are spread "
                             "along it, its lowest first objective first."},
                            {front_table(r)},
                            {}});
  }
  io::ReportSection figs{"Figures", {}, {}, {}};
  for (const auto& f : figures)
    figs.images.push_back({f.filename().string(), io::read_text(f, "a figure just written"), 900});
  rep.sections.push_back(std::move(figs));
  io::write_file_atomic(dir / "report.html", io::report_html(rep));
}

void run_design_command(const DesignArgs& a) {
  // Everything in the file is checked before a folder is touched or a design simulated.
  const design::DesignSpec spec = design::read_design_file(a.file);
  io::OutputFolder out(a.out, "design", {"--out", {}});
  add_file_inputs(out, {a.file, spec.base});
  Progress progress("design " + spec.name);
  design::AdvisorOptions o;
  o.threads = a.threads;
  o.progress = [&](const std::string&, std::size_t done, std::size_t total) {
    progress.update(total ? std::min(1.0, static_cast<double>(done) / static_cast<double>(total))
                          : 0.0);
  };
  const design::DesignResult r = design::run_design(spec, o);
  progress.done();
  io::write_file_atomic(out.staging() / "design.json", design::design_json(r));
  io::write_file_atomic(out.staging() / "design.csv", design::design_csv(r));
  if (!a.no_figures) {
    std::vector<fs::path> figures;
    if (r.spec.objective.second) figures.push_back(design_pareto_figure(out.staging(), r));
    for (const fs::path& f : design_profiles_figures(out.staging(), r)) figures.push_back(f);
    write_report(out.staging(), r, figures);
  }
  out.publish();
  fmt::print("{}\n", summary_text(r));
  for (const auto& row : confirmed_rows(r)) {
    std::string line;
    for (const auto& cell : row) line += (line.empty() ? "" : "  ") + cell;
    fmt::print("{}\n", line);
  }
  fmt::print("-> {}\n", a.out);
}

}  // namespace

void add_design_command(CLI::App& app) {
  auto args = std::make_shared<DesignArgs>();
  auto* cmd = app.add_subcommand(
      "design",
      "Rig design advisor: searches the design file's variables (scene keys and calibrate.*\n"
      "options, within bounds) for the rig whose Kc uncertainty, predicted from the GUM budget\n"
      "of the design's recording (its swing lines from a twin with the protractor exact), is\n"
      "smallest under its constraints (NLopt: a global then a local algorithm), then confirms\n"
      "the best designs and the base scene by Monte Carlo on common seeds (reference:\n"
      "encoder judges the Kc against the encoder; the rms is compared with the rms, the\n"
      "spread with the spread). A constraint may name swing_beyond_table_deg. With two\n"
      "objectives (minimize: [a, b]) it scans their Pareto front (the first minimised under\n"
      "bounds on the second) and confirms designs spread along it. Publishes DIR/design.json,\n"
      "DIR/design.csv (every evaluation), DIR/fig_design_profiles.png (four variables a\n"
      "page: fig_design_profiles_2.png the next four; and DIR/fig_design_pareto.png) and\n"
      "DIR/report.html. File format and the prediction:\n"
      "docs/design.md.");
  cmd->add_option("design", args->file, "The design file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "Output folder (created if missing)")->required();
  cmd->add_option("--threads", args->threads, "Threads of the Monte Carlo (0: one per core)")
      ->check(whole_number_validator(0, 1024));
  cmd->add_flag("--no-figures", args->no_figures, "Leave out the figure and report.html");
  cmd->callback([args] { run_design_command(*args); });
}

}  // namespace gyrorig::app
