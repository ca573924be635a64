#include "sweep_report.hpp"

#include <fmt/core.h>

#include <cmath>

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

io::ReportTable ranked_table(const sweep::SweepPlan& plan,
                             const std::vector<sweep::PointSummary>& ranked) {
  io::ReportTable t;
  t.caption = "Design points, best first (objective: " +
              std::string(plan.spec().objective.minimize ? "minimize " : "maximize ") + "mean " +
              plan.spec().objective.column + " over " + std::to_string(plan.spec().seeds) +
              " seeds)";
  t.header = {"rank", "point"};
  for (const auto& k : plan.design().keys) t.header.push_back(k);
  t.header.insert(t.header.end(), {"ok", "failed", "objective"});
  for (std::size_t c = 0; c < t.header.size(); ++c)
    if (c < 2 || c >= 2 + plan.design().keys.size()) t.numeric_columns.push_back(c);
  for (std::size_t r = 0; r < ranked.size() && r < 50; ++r) {
    const auto& p = ranked[r];
    std::vector<std::string> row = {std::to_string(p.rank), std::to_string(p.point)};
    for (const auto& v : plan.design().points[p.point]) row.push_back(v);
    row.insert(row.end(), {std::to_string(p.ok), std::to_string(p.failed), cell(p.objective)});
    t.rows.push_back(std::move(row));
  }
  if (!t.rows.empty()) t.highlight_rows = {0};
  return t;
}

// The rig at the release of the point's first case, as the scene's camera sees it.
std::string frame_png(const sweep::SweepPlan& plan, std::size_t point) {
  const sweep::CaseSetup setup = plan.setup(point * plan.spec().seeds);
  const scene::Scene s = plan.scene(setup);
  const auto physics = pipeline::simulate_physics(s);
  const auto frames = pipeline::frames_at(s, *physics, {physics->trace.release_t_s});
  RenderOptions ro;
  ro.width_px = 480;
  ro.height_px = 360;
  renders::Renderer renderer(camera_for(s, ro));
  return renders::encode_png(renderer.render(frames.front().scene));
}

io::ReportSection frames_section(const sweep::SweepPlan& plan,
                                 const std::vector<sweep::PointSummary>& ranked) {
  io::ReportSection s{"The rig at the best and the worst design point", {}, {}, {}};
  if (ranked.empty()) return s;
  const auto describe = [&](const sweep::PointSummary& p) {
    std::string d = "point " + std::to_string(p.point) + " (rank " + std::to_string(p.rank) + ")";
    for (std::size_t k = 0; k < plan.design().keys.size(); ++k)
      d += ", " + plan.design().keys[k] + " = " + plan.design().points[p.point][k];
    return d;
  };
  try {
    s.images.push_back(
        {"best: " + describe(ranked.front()), frame_png(plan, ranked.front().point), 0});
    if (ranked.size() > 1)
      s.images.push_back(
          {"worst: " + describe(ranked.back()), frame_png(plan, ranked.back().point), 0});
    s.paragraphs.push_back("Each frame is the rig at release, drawn from its Simbody model.");
  } catch (const renders::GlUnavailable& e) {
    s.paragraphs.push_back(std::string("No frames: OpenGL could not be had (") + e.what() + ").");
  }
  return s;
}

}  // namespace

void write_sweep_report(const fs::path& dir, const sweep::SweepPlan& plan,
                        const std::vector<sweep::CaseResult>& cases,
                        const std::vector<sweep::PointSummary>& ranked) {
  const auto figures = write_sweep_figures(dir, plan, cases, ranked);
  const auto& spec = plan.spec();
  std::size_t failed = 0;
  for (const auto& c : cases) failed += c.status != "ok" && c.status != "not_run";
  io::Report r;
  r.title = "gyrorig sweep " + spec.name;
  r.facts = {{"description", spec.description},
             {"sweep file", fs::path(spec.file).filename().string()},
             {"base scene", fs::path(spec.base).filename().string()},
             {"cases", fmt::format("{} ({} design points x {} seeds), {} failed", plan.cases(),
                                   plan.design().points.size(), spec.seeds, failed)},
             {"seed", std::to_string(spec.base_seed)},
             {"gyrorig", core::kVersion}};
  io::ReportSection designs{"Designs", {}, {ranked_table(plan, ranked)}, {}};
  if (!ranked.empty()) designs.paragraphs.push_back(sweep::best_point(plan, ranked));
  r.sections.push_back(std::move(designs));
  io::ReportSection figs{"Figures", {}, {}, {}};
  for (const auto& f : figures)
    figs.images.push_back({f.filename().string(), io::read_text(f, "a figure just written"), 900});
  r.sections.push_back(std::move(figs));
  r.sections.push_back(frames_section(plan, ranked));
  io::write_file_atomic(dir / "report.html", io::report_html(r));
}

}  // namespace gyrorig::app
