#include "validate_stage.hpp"

#include <fmt/core.h>

#include "figures_validate.hpp"
#include "gyrorig/core/version.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/csv.hpp"
#include "gyrorig/io/html_report.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "gyrorig/sweep/results.hpp"
#include "gyrorig/validate/junit.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;

std::string criteria_csv(const validate::SuiteOutcome& outcome) {
  std::string out = "suite,case,criterion,measured,limit,pass,known_failure,detail\n";
  for (const auto& c : outcome.cases) {
    for (const auto& r : c.criteria) {
      for (const std::string& f : {outcome.name, c.name, r.label, r.measured, r.limit}) {
        out += sweep::csv_field(f) + ",";
      }
      out += std::string(r.pass ? "1," : "0,") + (c.known_failure ? "1," : "0,") +
             sweep::csv_field(r.detail) + "\n";
    }
  }
  return out;
}

namespace {

io::ReportTable verdict_table(const validate::SuiteOutcome& o) {
  io::ReportTable t;
  t.caption = "Cases";
  t.header = {"case", "seeds", "criteria", "failed", "verdict", "wall time (s)"};
  t.numeric_columns = {1, 2, 3, 5};
  for (std::size_t i = 0; i < o.cases.size(); ++i) {
    const auto& c = o.cases[i];
    std::size_t failed = 0;
    for (const auto& r : c.criteria) failed += !r.pass;
    t.rows.push_back({c.name, std::to_string(c.seeds.size()), std::to_string(c.criteria.size()),
                      std::to_string(failed), to_string(c.verdict()),
                      fmt::format("{:.2f}", c.wall_s)});
    if (c.verdict() == validate::CaseVerdict::kFail) t.highlight_rows.push_back(i);
  }
  return t;
}

io::ReportSection case_section(const validate::CaseOutcome& c, const fs::path& figure) {
  io::ReportSection s;
  s.title = c.name + ": " + to_string(c.verdict());
  if (c.known_failure) s.paragraphs.push_back("A known failure: expected to fail.");
  io::ReportTable t;
  t.header = {"criterion", "measured", "limit", "result", "detail"};
  t.numeric_columns = {1};
  for (std::size_t i = 0; i < c.criteria.size(); ++i) {
    const auto& r = c.criteria[i];
    t.rows.push_back({r.label, r.measured, r.limit, r.pass ? "pass" : "fail", r.detail});
    if (!r.pass) t.highlight_rows.push_back(i);
  }
  s.tables.push_back(std::move(t));
  if (!figure.empty()) {
    s.images.push_back({figure.filename().string() +
                            ": each seed's error (dot) and 95 % interval (bar); an honest "
                            "interval crosses the grey line in about 19 of 20 seeds",
                        io::read_text(figure, "a figure just written"), 900});
  }
  // What an external calibrator said, seed by seed (cut: a chatty one would fill the page).
  for (std::size_t k = 0; k < c.calibrator_logs.size(); ++k) {
    if (c.calibrator_logs[k].empty()) continue;
    s.paragraphs.push_back("calibrator output, seed " + std::to_string(k) + ": " +
                           c.calibrator_logs[k].substr(0, 2000));
  }
  return s;
}

// A private folder for the calibrator's seeds, removed with the object.
struct TempWork {
  fs::path dir;
  TempWork() : dir(validate::make_calibrator_work()) {}
  ~TempWork() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  TempWork(const TempWork&) = delete;
  TempWork& operator=(const TempWork&) = delete;
};

}  // namespace

std::string suite_report_html(const validate::SuiteOutcome& o,
                              const std::vector<fs::path>& figures) {
  io::Report r;
  r.title = "Validation suite " + o.name;
  r.facts = {{"suite file", o.file},
             {"gyrorig", core::kVersion},
             {"result", o.passed() ? "pass" : std::to_string(o.failed_cases()) + " cases failed"},
             {"wall time", fmt::format("{:.1f} s", o.wall_s)}};
  io::ReportSection summary;
  summary.title = "Summary";
  if (!o.description.empty()) summary.paragraphs.push_back(o.description);
  summary.tables.push_back(verdict_table(o));
  r.sections.push_back(std::move(summary));
  for (std::size_t i = 0; i < o.cases.size(); ++i) {
    r.sections.push_back(case_section(o.cases[i], i < figures.size() ? figures[i] : fs::path()));
  }
  return io::report_html(r);
}

validate::SuiteOutcome run_validate_command(const validate::SuiteSpec& suite,
                                            const ValidateCommandOptions& options) {
  // Taken before any case runs, so a folder another run holds is refused at once.
  std::optional<io::OutputFolder> out;
  if (options.out) out.emplace(*options.out, "validate");
  validate::SuiteRunOptions ro;
  ro.threads = options.threads;
  // The seeds' lab folders live only as long as the run: the report keeps what was said.
  std::optional<TempWork> work;
  if (options.calibrator) {
    work.emplace();
    ro.calibrator =
        validate::ExternalCalibrator{*options.calibrator, options.calibrator_timeout_s, work->dir};
  }
  ro.progress = [&](std::size_t done, std::size_t cases) {
    fmt::print(stderr, "validate: case {}/{} done\n", done, cases);
  };
  const validate::SuiteOutcome outcome = validate::run_suite(suite, ro);
  fmt::print("{}", validate::suite_table(outcome));
  const std::string junit = validate::junit_xml(outcome);
  if (options.junit) io::write_file_atomic(*options.junit, junit);
  if (out) {
    io::write_file_atomic(out->staging() / "junit.xml", junit);
    io::write_file_atomic(out->staging() / "criteria.csv", criteria_csv(outcome));
    std::vector<fs::path> figures;
    for (std::size_t i = 0; i < outcome.cases.size(); ++i) {
      figures.push_back(
          case_interval_figure(out->staging(), i, outcome.cases[i], suite.cases[i].channel));
    }
    io::write_file_atomic(out->staging() / "report.html", suite_report_html(outcome, figures));
    out->publish();
  }
  return outcome;
}

}  // namespace gyrorig::app
