#include "figures_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>

#include "plot.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;
using namespace plot;

namespace {

// The channel and method the figures follow: the objective's, else the first channel's
// least squares.
struct Focus {
  std::string channel, method;
  std::size_t err_mean, err_sd, width, coverage;  // indices into PointSummary::stats
};

Focus focus_of(const sweep::SweepPlan& plan) {
  const auto& spec = plan.spec();
  Focus f{spec.channels.front(), "least_squares", 0, 0, 0, 0};
  const std::string& col = spec.objective.column;
  const auto dot = col.find('.');
  const auto dot2 = dot == std::string::npos ? dot : col.find('.', dot + 1);
  if (dot2 != std::string::npos &&
      std::count(spec.channels.begin(), spec.channels.end(), col.substr(0, dot))) {
    f.channel = col.substr(0, dot);
    f.method = col.substr(dot + 1, dot2 - dot - 1);
    // <channel>.encoder.<method>.<metric>: the method against the encoder, and
    // <channel>.all_references.<method>.<metric>: over every reference at once.
    const auto dot3 = col.find('.', dot2 + 1);
    if ((f.method + "." == sweep::kEncoderPrefix ||
         f.method + "." == sweep::kAllReferencesPrefix) &&
        dot3 != std::string::npos) {
      f.method = col.substr(dot + 1, dot3 - dot - 1);
    }
  }
  const auto stats = sweep::summary_stat_columns(spec.channels, spec.encoder);
  const auto at = [&](const char* s) {
    const auto it = std::find(stats.begin(), stats.end(), f.channel + "." + f.method + "." + s);
    return static_cast<std::size_t>(it - stats.begin());
  };
  f.err_mean = at("abs_scale_err_pct_mean");
  f.err_sd = at("abs_scale_err_pct_sd");
  f.width = at("ci95_width_pct_mean");
  f.coverage = at("coverage");
  return f;
}

// The value of key k at every point, or an empty vector if one is not a number.
std::vector<double> key_values(const sweep::SweepPlan& plan, std::size_t k) {
  std::vector<double> out;
  for (const auto& p : plan.design().points) {
    char* end = nullptr;
    const double v = std::strtod(p[k].c_str(), &end);
    if (end == p[k].c_str() || *end != '\0' || !std::isfinite(v)) return {};
    out.push_back(v);
  }
  return out;
}

// The numeric keys that take more than one value: the ones worth an axis.
std::vector<std::size_t> varied_keys(const sweep::SweepPlan& plan) {
  std::vector<std::size_t> varied;
  for (std::size_t k = 0; k < plan.design().keys.size(); ++k) {
    const auto v = key_values(plan, k);
    if (!v.empty() && std::any_of(v.begin(), v.end(), [&](double x) { return x != v[0]; }))
      varied.push_back(k);
  }
  return varied;
}

// Per point (by point index), the stats of its summary.
std::vector<const sweep::PointSummary*> by_point(const std::vector<sweep::PointSummary>& ranked) {
  std::vector<const sweep::PointSummary*> out(ranked.size());
  for (const auto& p : ranked) out[p.point] = &p;
  return out;
}

Range range_of(const std::vector<double>& v, double headroom) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v) {
    if (std::isfinite(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  return padded(lo, hi, headroom);
}

fs::path error_figure(const fs::path& dir, const sweep::SweepPlan& plan,
                      const std::vector<sweep::PointSummary>& ranked, const Focus& f) {
  std::vector<std::size_t> keys = varied_keys(plan);
  if (keys.size() > 4) keys.resize(4);  // a page of four plots stays readable
  FigureFile file(dir / "fig_sweep_error.png");
  {
    auto pls = open_png(file.tmp(), std::max<int>(1, static_cast<int>(keys.size())));
    const auto pts = by_point(ranked);
    for (const std::size_t k : keys) {
      const auto x = key_values(plan, k);
      std::vector<double> err, lo, hi, width;
      for (std::size_t p = 0; p < x.size(); ++p) {
        const auto& s = pts[p]->stats;
        err.push_back(s[f.err_mean]);
        lo.push_back(s[f.err_mean] - s[f.err_sd]);
        hi.push_back(s[f.err_mean] + s[f.err_sd]);
        width.push_back(s[f.width]);
      }
      std::vector<double> all = hi;
      all.insert(all.end(), width.begin(), width.end());
      all.push_back(0.0);
      const Range xr = range_of(x, 0.0), yr = range_of(all, 0.2);
      frame(*pls, xr.lo, xr.hi, yr.lo, yr.hi, plan.design().keys[k].c_str(), "% of the true Kc",
            // The x axis names the key; a title naming it too ran off a 1200 px figure
            // for sensors.encoder.* keys with an encoder method.
            ("Kc error of " + f.method + " over the seeds").c_str());
      pls->col0(kBlue);
      for (std::size_t p = 0; p < x.size(); ++p) {
        if (std::isfinite(lo[p]) && std::isfinite(hi[p])) pls->join(x[p], lo[p], x[p], hi[p]);
      }
      pls->poin(static_cast<PLINT>(x.size()), x.data(), err.data(), 17);
      pls->col0(kOrange);
      pls->poin(static_cast<PLINT>(x.size()), x.data(), width.data(), 4);
      note(*pls, kBlue, 0, "mean |Kc error| over the seeds, bar: +- 1 sd");
      note(*pls, kOrange, 1, "mean width of the 95 % interval");
    }
    if (keys.empty()) {
      frame(*pls, 0, 1, 0, 1, "", "", "no numeric key was varied");
    }
  }
  return file.commit();
}

fs::path coverage_figure(const fs::path& dir, const std::vector<sweep::PointSummary>& ranked,
                         const Focus& f) {
  FigureFile file(dir / "fig_sweep_coverage.png");
  {
    auto pls = open_png(file.tmp(), 1);
    const auto pts = by_point(ranked);
    std::vector<double> x, y;
    for (std::size_t p = 0; p < pts.size(); ++p) {
      x.push_back(static_cast<double>(p));
      y.push_back(pts[p]->stats[f.coverage]);
    }
    // Below 0 so that a point that covers no seed is not drawn on the axis itself.
    frame(*pls, -0.5, static_cast<double>(pts.size()) - 0.5, -0.05, 1.15, "design point",
          "share of seeds covered",
          ("95 % interval coverage of the true Kc (" + f.method + ")").c_str());
    pls->col0(kGrey);
    pls->join(-0.5, 0.95, static_cast<double>(pts.size()) - 0.5, 0.95);
    pls->col0(kGreen);
    for (std::size_t p = 0; p < x.size(); ++p) {
      if (std::isfinite(y[p])) pls->join(x[p], 0.0, x[p], y[p]);
    }
    pls->poin(static_cast<PLINT>(x.size()), x.data(), y.data(), 4);
    note(*pls, kGrey, 0, "grey: the nominal 95 %");
  }
  return file.commit();
}

}  // namespace

fs::path envelope_figure(const fs::path& dir, const sweep::SweepPlan& plan,
                         const std::vector<sweep::CaseResult>& cases);
fs::path heatmap_figure(const fs::path& dir, const sweep::SweepPlan& plan,
                        const std::vector<sweep::PointSummary>& ranked, std::size_t kx,
                        std::size_t ky);

std::vector<fs::path> write_sweep_figures(const fs::path& dir, const sweep::SweepPlan& plan,
                                          const std::vector<sweep::CaseResult>& cases,
                                          const std::vector<sweep::PointSummary>& ranked) {
  const std::lock_guard<std::mutex> lock(plplot_mutex());
  const Focus f = focus_of(plan);
  std::vector<fs::path> out = {error_figure(dir, plan, ranked, f), coverage_figure(dir, ranked, f),
                               envelope_figure(dir, plan, cases)};
  // A heat map when exactly two numeric keys take more than one value on a grid.
  const std::vector<std::size_t> varied = varied_keys(plan);
  if (varied.size() == 2 && plan.spec().sample_points() == 1) {
    out.push_back(heatmap_figure(dir, plan, ranked, varied[0], varied[1]));
  }
  return out;
}

}  // namespace gyrorig::app
