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
  const Range xr = padded(v.min, v.max), yr = padded(std::min(lo, 0.0), hi, 0.25);
  std::string title =
      "predicted " + design::to_string(r.spec.objective.quantity) + " along " + v.key;
  if (v.kind == design::VariableKind::kChoice) {
    title += " (";
    for (std::size_t c = 0; c < v.choices.size(); ++c)
      title += (c ? ", " : "") + std::to_string(c) + ": " + v.choices[c];
    title += ")";
  }
  frame(pls, xr.lo, xr.hi, yr.lo, yr.hi, v.key.c_str(), "objective", title.c_str());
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

}  // namespace

fs::path design_profiles_figure(const fs::path& dir, const design::DesignResult& r) {
  const std::lock_guard<std::mutex> lock(plplot_mutex());
  std::size_t n = std::min<std::size_t>(r.profiles.size(), 4);  // four plots stay readable
  FigureFile file(dir / "fig_design_profiles.png");
  {
    auto pls = open_png(file.tmp(), static_cast<int>(n));
    for (std::size_t i = 0; i < n; ++i) profile_plot(*pls, r, r.profiles[i]);
  }
  return file.commit();
}

}  // namespace gyrorig::app
