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
                    pct(c.measured.sd_pct), pct(c.predicted_rms_pct), pct(c.measured.rms_pct),
                    fmt::format("{}/{}", c.measured.ok, c.measured.seeds)});
  };
  for (std::size_t i = 0; i < r.confirmed.size(); ++i) row(std::to_string(i + 1), r.confirmed[i]);
  row("base", r.base);
  return rows;
}

const std::vector<std::string>& confirmed_header() {
  static const std::vector<std::string> h = {"rank",          "values",          "predicted sd %",
                                             "measured sd %", "predicted rms %", "measured rms %",
                                             "seeds ok"};
  return h;
}

std::string summary_text(const design::DesignResult& r) {
  const auto& best = r.confirmed.front();
  return fmt::format(
      "optimum: predicted {} {} % (u_c {} %), measured rms {} % over {} seeds; the base scene "
      "as written: measured rms {} % ({}x the optimum's); the optimum's budget is dominated by "
      "{}",
      design::to_string(r.spec.objective.quantity), pct(r.evaluations[best.evaluation].objective),
      pct(best.predicted_sd_pct), pct(best.measured.rms_pct), best.measured.seeds,
      pct(r.base.measured.rms_pct),
      fmt::format("{:.2f}", r.base.measured.rms_pct / best.measured.rms_pct),
      r.evaluations[best.evaluation].budget.dominant);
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
      {2, 3, 4, 5}};
  rep.sections.push_back({"Designs", {summary_text(r)}, {t}, {}});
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
    write_report(out.staging(), r, {design_profiles_figure(out.staging(), r)});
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
      "the best designs and the base scene by Monte Carlo on common seeds. Publishes\n"
      "DIR/design.json, DIR/design.csv (every evaluation), DIR/fig_design_profiles.png and\n"
      "DIR/report.html. File format and the prediction: docs/design.md.");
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
