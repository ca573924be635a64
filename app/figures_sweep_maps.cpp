// The sweep's two figures drawn per design point rather than per key: the swing envelope of
// each point and the heat map of the objective over a two-key grid.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include "figures_sweep.hpp"
#include "plot.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;
using namespace plot;

namespace {

struct PointMotion {
  double omega_n = 0.0, zeta = 0.0, swing_s = 0.0;
  int n = 0;
};

// Each point's mean linear-model constants and swing over its ok cases.
std::vector<PointMotion> motions(const sweep::SweepPlan& plan,
                                 const std::vector<sweep::CaseResult>& cases) {
  std::vector<PointMotion> m(plan.design().points.size());
  for (const auto& c : cases) {
    if (c.status != core::TrialStatus::kOk || !std::isfinite(c.zeta) || !std::isfinite(c.swing_s))
      continue;
    PointMotion& p = m[c.id.point];
    p.omega_n += c.omega_n_rad_s;
    p.zeta += c.zeta;
    p.swing_s += c.swing_s;
    ++p.n;
  }
  for (auto& p : m) {
    if (p.n > 0) {
      p.omega_n /= p.n;
      p.zeta /= p.n;
      p.swing_s /= p.n;
    }
  }
  return m;
}

double number(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

}  // namespace

fs::path envelope_figure(const fs::path& dir, const sweep::SweepPlan& plan,
                         const std::vector<sweep::CaseResult>& cases) {
  const auto m = motions(plan, cases);
  double t_max = 1.0;
  for (const auto& p : m) t_max = std::max(t_max, p.swing_s);
  FigureFile file(dir / "fig_sweep_envelope.png");
  {
    auto pls = open_png(file.tmp(), 1);
    frame(*pls, 0.0, t_max, 0.0, 115.0, "time since release (s)", "amplitude (% of release)",
          "Swing envelope of each design point (linear model)");
    const int colours[] = {kBlue, kRed, kGreen, kOrange, kPurple, kGrey};
    std::size_t drawn = 0;
    for (std::size_t p = 0; p < m.size(); ++p) {
      if (m[p].n == 0) continue;
      std::vector<double> t, a;
      for (int i = 0; i <= 200; ++i) {
        t.push_back(m[p].swing_s * i / 200.0);
        a.push_back(100.0 * std::exp(-m[p].zeta * m[p].omega_n * t.back()));
      }
      pls->col0(colours[p % 6]);
      pls->line(static_cast<PLINT>(t.size()), t.data(), a.data());
      ++drawn;
    }
    note(*pls, kInk, 0,
         std::to_string(drawn) + " points: exp(-zeta omega_n t) with each point's zeta, omega_n");
    note(*pls, kInk, 1, "each curve ends where its swing ended in Simbody");
  }
  return file.commit();
}

fs::path heatmap_figure(const fs::path& dir, const sweep::SweepPlan& plan,
                        const std::vector<sweep::PointSummary>& ranked, std::size_t kx,
                        std::size_t ky) {
  std::map<double, int> xs, ys;
  for (const auto& p : plan.design().points) {
    xs[number(p[kx])] = 0;
    ys[number(p[ky])] = 0;
  }
  int i = 0;
  for (auto& [v, k] : xs) k = i++;
  i = 0;
  for (auto& [v, k] : ys) k = i++;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : ranked) {
    if (std::isfinite(r.objective)) {
      lo = std::min(lo, r.objective);
      hi = std::max(hi, r.objective);
    }
  }
  FigureFile file(dir / "fig_sweep_heatmap.png");
  {
    auto pls = open_png(file.tmp(), 1);
    // Dark blue through teal to yellow (viridis' ends and middle): lightness grows with the
    // value, so the map reads in grey print too.
    PLFLT pos[] = {0.0, 0.5, 1.0}, r[] = {0.27, 0.13, 0.99}, g[] = {0.0, 0.57, 0.91},
          b[] = {0.33, 0.55, 0.15};
    pls->scmap1l(true, 3, pos, r, g, b, nullptr);
    // Beyond six columns a cell's text runs into its neighbours': the cells go unlabelled and
    // each axis names the values its first and last cells hold instead.
    const bool roomy = xs.size() <= 6 && ys.size() <= 12;
    const auto axis = [&](std::size_t k, const std::map<double, int>& cells) {
      if (roomy) return plan.design().keys[k] + " (cell)";
      return plan.design().keys[k] + " (cells: " + fmt("%.4g", cells.begin()->first) + " ... " +
             fmt("%.4g", cells.rbegin()->first) + ")";
    };
    frame(*pls, -0.5, static_cast<double>(xs.size()) - 0.5, -0.5,
          static_cast<double>(ys.size()) - 0.5, axis(kx, xs).c_str(), axis(ky, ys).c_str(),
          ("mean " + plan.spec().objective.metric + " (dark low, light high)").c_str());
    for (const auto& s : ranked) {
      const auto& p = plan.design().points[s.point];
      const double cx = xs[number(p[kx])], cy = ys[number(p[ky])];
      PLFLT px[] = {cx - 0.5, cx + 0.5, cx + 0.5, cx - 0.5};
      PLFLT py[] = {cy - 0.5, cy - 0.5, cy + 0.5, cy + 0.5};
      const bool ok = std::isfinite(s.objective);
      if (ok) {
        pls->col1(hi > lo ? (s.objective - lo) / (hi - lo) : 0.5);
      } else {
        pls->col0(kGrey);
      }
      pls->fill(4, px, py);
      if (!roomy) continue;
      pls->col0(ok && hi > lo && (s.objective - lo) / (hi - lo) > 0.5 ? kInk : kBackground);
      // Each cell names its point: the axes count cells, the values are written in them.
      pls->ptex(cx, cy + 0.12, 1.0, 0.0, 0.5,
                (ok ? fmt("%.3g", s.objective) : std::string("failed")).c_str());
      pls->schr(0.0, 0.8);
      pls->ptex(cx, cy - 0.22, 1.0, 0.0, 0.5, (p[kx] + ", " + p[ky]).c_str());
      pls->schr(0.0, 1.25);
    }
  }
  return file.commit();
}

}  // namespace gyrorig::app
