#include "figures_design.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "plot.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;
using namespace plot;

namespace {

// One variable's profile: feasible points joined, infeasible ones as crosses, the optimum as
// a ring; a choice's axis is its index, the choices named in the title.
void profile_plot(plstream& pls, const design::DesignResult& r, const design::Profile& p) {
  const auto& v = r.spec.variables[p.variable];
  std::vector<double> x, y, xi, yi;
  for (std::size_t k : p.evaluations) {
    const auto& e = r.evaluations[k];
    if (!e.ok) continue;
    (e.feasible ? x : xi).push_back(e.x[p.variable]);
    (e.feasible ? y : yi).push_back(e.objective);
  }
  std::vector<double> all = y;
  all.insert(all.end(), yi.begin(), yi.end());
  const auto [lo, hi] = all.empty() ? std::pair{0.0, 1.0}
                                    : std::pair{*std::min_element(all.begin(), all.end()),
                                                *std::max_element(all.begin(), all.end())};
  // The three notes fill the top 45 % of a panel a third of the page high: the data keeps
  // below them (a quarter of headroom let a cross at the range's end run into the legend).
  const Range xr = padded(v.min, v.max), yr = padded(std::min(lo, 0.0), hi, 0.9);
  const std::string title =
      "predicted " + design::to_string(r.spec.objective.quantity) + " along " + v.key;
  // A choice's axis is its index: each tick is labelled by the choice (a list in the title
  // ran past the page for long keys).
  if (v.kind == design::VariableKind::kChoice) {
    frame_choices(pls, xr.lo, xr.hi, yr.lo, yr.hi, v.choices, v.key.c_str(), "objective",
                  title.c_str());
  } else {
    frame(pls, xr.lo, xr.hi, yr.lo, yr.hi, v.key.c_str(), "objective", title.c_str());
  }
  pls.col0(kBlue);
  if (x.size() > 1) pls.line(static_cast<PLINT>(x.size()), x.data(), y.data());
  if (!x.empty()) pls.poin(static_cast<PLINT>(x.size()), x.data(), y.data(), 17);
  pls.col0(kRed);
  if (!xi.empty()) pls.poin(static_cast<PLINT>(xi.size()), xi.data(), yi.data(), 5);
  const auto& best = r.evaluations[r.optimum];
  double bx = best.x[p.variable], by = best.objective;
  pls.col0(kOrange);
  pls.poin(1, &bx, &by, 4);
  note(pls, kBlue, 0, "feasible designs, the others at the optimum");
  note(pls, kRed, 1, "x: misses a constraint");
  note(pls, kOrange, 2, "o: the optimum");
}

// A quantity's axis label with its unit, read from the name's suffix.
std::string axis_label(design::Quantity q) {
  const std::string n = design::to_string(q);
  const auto ends = [&n](const std::string& s) {
    return n.size() > s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0;
  };
  if (ends("_pct")) return n + " (% of Kc)";
  if (ends("_s")) return n + " (s)";
  if (ends("_kg")) return n + " (kg)";
  if (ends("_deg")) return n + " (deg)";
  if (ends("_fraction")) return n + " (of the gyro's full scale)";
  return n;
}

// x: the second objective (each scan's bound), y: the first (what each scan minimised).
void pareto_plot(plstream& pls, const design::DesignResult& r) {
  const design::Quantity a = r.spec.objective.quantity, b = *r.spec.objective.second;
  std::vector<double> x, y, xi, yi, fx, fy, cx, cy;
  for (const auto& e : r.evaluations) {
    if (!e.ok || e.phase == "base" || !std::isfinite(e.quantity(a)) ||
        !std::isfinite(e.quantity(b)))
      continue;
    (e.feasible ? x : xi).push_back(e.quantity(b));
    (e.feasible ? y : yi).push_back(e.quantity(a));
  }
  for (std::size_t i : r.front) fx.push_back(r.evaluations[i].quantity(b));
  for (std::size_t i : r.front) fy.push_back(r.evaluations[i].quantity(a));
  for (const auto& c : r.confirmed) cx.push_back(r.evaluations[c.evaluation].quantity(b));
  for (const auto& c : r.confirmed) cy.push_back(r.evaluations[c.evaluation].quantity(a));
  std::vector<double> ax = x, ay = y;
  ax.insert(ax.end(), xi.begin(), xi.end());
  ay.insert(ay.end(), yi.begin(), yi.end());
  if (ax.empty()) ax = ay = {0.0, 1.0};
  const Range xr =
      padded(*std::min_element(ax.begin(), ax.end()), *std::max_element(ax.begin(), ax.end()));
  const double y_lo = *std::min_element(ay.begin(), ay.end());
  const double y_hi = *std::max_element(ay.begin(), ay.end());
  const std::string title =
      "the Pareto front, predicted: " + std::to_string(r.front.size()) + " designs";
  // A front spanning a decade or more (0.05 % to 0.4 % of Kc) is squeezed into the bottom
  // rows of a linear axis: such a y is drawn on log10, every value then log10 of itself.
  if (y_lo > 0.0 && y_hi > 10.0 * y_lo) {
    for (auto* v : {&y, &yi, &fy, &cy})
      for (double& e : *v) e = std::log10(e);
    const Range yr = padded(std::log10(y_lo), std::log10(y_hi), 0.25);
    frame_log_y(pls, xr.lo, xr.hi, yr.lo, yr.hi, axis_label(b).c_str(), axis_label(a).c_str(),
                title.c_str());
  } else {
    const Range yr = padded(std::min(0.0, y_lo), y_hi, 0.25);
    frame(pls, xr.lo, xr.hi, yr.lo, yr.hi, axis_label(b).c_str(), axis_label(a).c_str(),
          title.c_str());
  }
  pls.col0(kGrey);
  if (!x.empty()) pls.poin(static_cast<PLINT>(x.size()), x.data(), y.data(), 17);
  pls.col0(kRed);
  if (!xi.empty()) pls.poin(static_cast<PLINT>(xi.size()), xi.data(), yi.data(), 5);
  pls.col0(kBlue);
  if (fx.size() > 1) pls.line(static_cast<PLINT>(fx.size()), fx.data(), fy.data());
  if (!fx.empty()) pls.poin(static_cast<PLINT>(fx.size()), fx.data(), fy.data(), 17);
  pls.col0(kOrange);
  if (!cx.empty()) pls.poin(static_cast<PLINT>(cx.size()), cx.data(), cy.data(), 4);
  note(pls, kGrey, 0, "every feasible design evaluated");
  note(pls, kRed, 1, "x: misses a constraint");
  note(pls, kBlue, 2, "the front (line): no feasible design evaluated is lower in both");
  note(pls, kOrange, 3, "o: confirmed by Monte Carlo");
}

}  // namespace

fs::path design_pareto_figure(const fs::path& dir, const design::DesignResult& r) {
  const std::lock_guard<std::mutex> lock(plplot_mutex());
  FigureFile file(dir / "fig_design_pareto.png");
  {
    auto pls = open_png(file.tmp(), 1);
    pareto_plot(*pls, r);
  }
  return file.commit();
}

std::vector<fs::path> design_profiles_figures(const fs::path& dir, const design::DesignResult& r) {
  const std::lock_guard<std::mutex> lock(plplot_mutex());
  constexpr std::size_t kPerPage = 4;  // four plots to a page stay readable
  std::vector<fs::path> out;
  for (std::size_t first = 0; first == 0 || first < r.profiles.size(); first += kPerPage) {
    const std::size_t n = std::min(kPerPage, r.profiles.size() - first);
    const std::string name =
        first == 0 ? "fig_design_profiles.png"
                   : "fig_design_profiles_" + std::to_string(first / kPerPage + 1) + ".png";
    FigureFile file(dir / name);
    {
      auto pls = open_png(file.tmp(), static_cast<int>(std::max<std::size_t>(n, 1)));
      for (std::size_t i = first; i < first + n; ++i) profile_plot(*pls, r, r.profiles[i]);
    }
    out.push_back(file.commit());
  }
  return out;
}

}  // namespace gyrorig::app
