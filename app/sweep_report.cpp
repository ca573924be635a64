#include "sweep_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "figures_sweep.hpp"
#include "gyrorig/core/version.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/csv.hpp"
#include "gyrorig/io/html_report.hpp"
#include "gyrorig/pipeline/frames.hpp"
#include "gyrorig/renders_gl/png.hpp"
#include "gyrorig/renders_gl/renderer.hpp"
#include "gyrorig/sweep/number_text.hpp"
#include "render_stage.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;

namespace {

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "-"; }

// A design point's value as the reader wants it: a grid step of 1/9 is -40.55555555555556 in
// results.csv (exact, so it can be set again) but -40.5556 here; words and short numbers stay.
std::string shown(const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  const bool number = !value.empty() && end == value.c_str() + value.size() && std::isfinite(v);
  return number && value.size() > 8 ? fmt::format("{:.6g}", v) : value;
}

std::string span(const sweep::Interval95& i) {
  return std::isfinite(i.lo) ? cell(i.lo) + " ... " + cell(i.hi) : "-";
}

io::ReportTable ranked_table(const sweep::SweepPlan& plan,
                             const std::vector<sweep::PointSummary>& ranked) {
  io::ReportTable t;
  t.caption = "Design points, best first (objective: " +
              std::string(plan.spec().objective.minimize ? "minimize " : "maximize ") + "mean " +
              plan.spec().objective.column + " over " + std::to_string(plan.spec().seeds) +
              (plan.spec().common_seeds ? " common seeds; differences paired by seed)"
                                        : " seeds; differences by Welch's interval)");
  t.header = {"rank", "point"};
  for (const auto& k : plan.design().keys) t.header.push_back(k);
  t.header.insert(t.header.end(),
                  {"ok", "failed", "objective", "95 % interval", "difference to the best",
                   "its 95 % interval", "told from the best"});
  for (std::size_t c = 0; c < t.header.size(); ++c)
    if (c < 2 || c >= 2 + plan.design().keys.size()) t.numeric_columns.push_back(c);
  for (std::size_t r = 0; r < ranked.size() && r < 50; ++r) {
    const auto& p = ranked[r];
    std::vector<std::string> row = {std::to_string(p.rank), std::to_string(p.point)};
    for (const auto& v : plan.design().points[p.point]) row.push_back(shown(v));
    const auto& d = p.diff_to_best;
    row.insert(row.end(), {std::to_string(p.ok), std::to_string(p.failed), cell(p.objective),
                           span(p.objective_ci95), cell(d.mean), span(d),
                           p.rank == 1                       ? "best"
                           : !std::isfinite(d.lo)            ? "-"
                           : p.indistinguishable_from_best() ? "no"
                                                             : "yes"});
    t.rows.push_back(std::move(row));
  }
  if (!t.rows.empty()) t.highlight_rows = {0};
  return t;
}

// The rig at the release of case `index`, as the scene's camera sees it.
std::string frame_png(const sweep::SweepPlan& plan, std::size_t index) {
  const scene::Scene s = plan.scene(plan.setup(index));
  const auto physics = pipeline::simulate_physics(s);
  const auto frames = pipeline::frames_at(s, *physics, {physics->trace.release_t_s});
  RenderOptions ro;
  ro.width_px = 480;
  ro.height_px = 360;
  renders::Renderer renderer(camera_for(s, ro));
  return renders::encode_png(renderer.render(frames.front().scene));
}

// The first case of `point` that ran ok: a failed case's scene may not even load (a sampled
// value outside its key's range), and the report must not fail where the sweep did not.
std::optional<std::size_t> ok_case_of(const sweep::SweepPlan& plan,
                                      const std::vector<sweep::CaseResult>& cases,
                                      std::size_t point) {
  const std::size_t seeds = plan.spec().seeds;
  for (std::size_t k = point * seeds; k < (point + 1) * seeds && k < cases.size(); ++k)
    if (cases[k].id.point == point && cases[k].status == core::TrialStatus::kOk) return k;
  return std::nullopt;
}

// The best and the worst ranked points that have an ok case to draw (the worst only when it
// is another point), each with that case.
std::vector<std::pair<const sweep::PointSummary*, std::size_t>> drawable_ends(
    const sweep::SweepPlan& plan, const std::vector<sweep::CaseResult>& cases,
    const std::vector<sweep::PointSummary>& ranked) {
  std::vector<std::pair<const sweep::PointSummary*, std::size_t>> ends;
  for (const auto& p : ranked) {
    if (const auto k = ok_case_of(plan, cases, p.point)) {
      ends.emplace_back(&p, *k);
      break;
    }
  }
  for (auto it = ranked.rbegin(); !ends.empty() && it != ranked.rend(); ++it) {
    if (&*it == ends.front().first) break;
    if (const auto k = ok_case_of(plan, cases, it->point)) {
      ends.emplace_back(&*it, *k);
      break;
    }
  }
  return ends;
}

io::ReportSection frames_section(const sweep::SweepPlan& plan,
                                 const std::vector<sweep::CaseResult>& cases,
                                 const std::vector<sweep::PointSummary>& ranked) {
  io::ReportSection s{"The rig at the best and the worst design point", {}, {}, {}};
  const auto describe = [&](const sweep::PointSummary& p) {
    std::string d = "point " + std::to_string(p.point) + " (rank " + std::to_string(p.rank) + ")";
    for (std::size_t k = 0; k < plan.design().keys.size(); ++k)
      d += ", " + plan.design().keys[k] + " = " + shown(plan.design().points[p.point][k]);
    return d;
  };
  const auto ends = drawable_ends(plan, cases, ranked);
  if (ends.empty()) {
    if (!ranked.empty()) s.paragraphs.push_back("No frames: every case failed.");
    return s;
  }
  try {
    for (std::size_t e = 0; e < ends.size(); ++e)
      s.images.push_back({(e == 0 ? "best: " : "worst: ") + describe(*ends[e].first),
                          frame_png(plan, ends[e].second), 0});
    s.paragraphs.push_back("Each frame is the rig at release, drawn from its Simbody model.");
  } catch (const renders::GlUnavailable& e) {
    s.paragraphs.push_back(std::string("No frames: OpenGL could not be had (") + e.what() + ").");
  }
  if (ends.back().first != &ranked.back())
    s.paragraphs.push_back(
        "The worst drawn is the worst point with a case that ran; the points "
        "ranked below it failed in every case.");
  return s;
}

}  // namespace

void write_sweep_report(const fs::path& dir, const sweep::SweepPlan& plan,
                        const std::vector<sweep::CaseResult>& cases,
                        const std::vector<sweep::PointSummary>& ranked) {
  const auto figures = write_sweep_figures(dir, plan, cases, ranked);
  const auto& spec = plan.spec();
  std::size_t failed = 0;
  for (const auto& c : cases)
    failed += c.status == core::TrialStatus::kFailed || c.status == core::TrialStatus::kError;
  io::Report r;
  r.title = "gyrorig sweep " + spec.name;
  r.facts = {{"description", spec.description},
             {"sweep file", fs::path(spec.file).filename().string()},
             {"base scene", fs::path(spec.base).filename().string()},
             {"cases", fmt::format("{} ({} design points x {} seeds), {} failed", plan.cases(),
                                   plan.design().points.size(), spec.seeds, failed)},
             {"seed", std::to_string(spec.base_seed) +
                          (spec.common_seeds ? ", common: seed j the same on every point"
                                             : ", each case its own")},
             {"gyrorig", core::kVersion}};
  io::ReportSection designs{"Designs", {}, {ranked_table(plan, ranked)}, {}};
  if (!ranked.empty()) {
    // A paragraph a line, its values as the table shows them (the terminal keeps them exact).
    std::istringstream best(sweep::best_point(plan, ranked, shown));
    for (std::string line; std::getline(best, line);) designs.paragraphs.push_back(line);
  }
  r.sections.push_back(std::move(designs));
  io::ReportSection figs{"Figures", {}, {}, {}};
  for (const auto& f : figures)
    figs.images.push_back({f.filename().string(), io::read_text(f, "a figure just written"), 900});
  r.sections.push_back(std::move(figs));
  r.sections.push_back(frames_section(plan, cases, ranked));
  io::write_file_atomic(dir / "report.html", io::report_html(r));
}

}  // namespace gyrorig::app
