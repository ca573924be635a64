#include "gyrorig/design/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace gyrorig::design {

namespace {

struct ScanArgs {
  const std::vector<double>& lo;
  const std::vector<double>& hi;
  const std::vector<double>& x0;
  const std::function<void()>& on_evaluation;
};

FrontScan run_scan(Model& model, const ScanArgs& a, std::size_t number, Quantity minimised,
                   std::optional<double> bound) {
  const DesignSpec& s = model.spec();
  const Quantity second = *s.objective.second;
  FrontScan scan;
  scan.minimised = minimised;
  scan.bound = bound;
  double least = 0.0;
  bool any = false;
  const std::string prefix = "scan" + std::to_string(number) + ".";
  const SearchFunction f = [&](const std::vector<double>& x, const char* phase) {
    const Evaluation& e = model.evaluate(x, prefix + phase);
    const double v2 = e.quantity(second);
    // Relative to the bound, as a file's constraint is to its limit.
    const double scale = bound && *bound != 0.0 ? std::abs(*bound) : 1.0;
    const double excess =
        bound && !(v2 <= *bound) ? (std::isfinite(v2) ? (v2 - *bound) / scale : 1.0) : 0.0;
    const double v = e.penalised(e.quantity(minimised), excess);
    if (!any || v < least) {
      any = true;
      least = v;
      scan.best = e.index;
      scan.found = e.ok && e.feasible && excess == 0.0;
    }
    if (a.on_evaluation) a.on_evaluation();
    return v;
  };
  scan.search = minimise(f, a.lo, a.hi, a.x0, {s.global.name, s.global.evaluations},
                         {s.local.name, s.local.evaluations}, s.seed);
  return scan;
}

// Any design evaluated, the profiles' too; the base scene as written is the comparison, not a
// candidate (its values may lie outside the variables' bounds).
bool usable(const Evaluation& e, Quantity a, Quantity b) {
  return e.ok && e.feasible && e.phase != "base" && std::isfinite(e.quantity(a)) &&
         std::isfinite(e.quantity(b));
}

}  // namespace

std::vector<FrontScan> scan_front(Model& model, const std::vector<double>& lo,
                                  const std::vector<double>& hi, const std::vector<double>& x0,
                                  const std::function<void()>& on_evaluation) {
  const ObjectiveSpec& o = model.spec().objective;
  const ScanArgs args{lo, hi, x0, on_evaluation};
  std::vector<FrontScan> scans;
  scans.push_back(run_scan(model, args, 0, o.quantity, std::nullopt));
  if (!scans[0].found) return scans;
  scans.push_back(run_scan(model, args, 1, *o.second, std::nullopt));
  const double at_first = model.evaluations()[scans[0].best].quantity(*o.second);
  const double least =
      scans[1].found ? model.evaluations()[scans[1].best].quantity(*o.second) : at_first;
  if (!(least < at_first)) return scans;  // the first's optimum is the second's too
  const double n = static_cast<double>(o.front_points - 1);
  for (std::size_t k = 0; k + 1 < o.front_points; ++k) {
    const double bound = least + (at_first - least) * static_cast<double>(k) / n;
    scans.push_back(run_scan(model, args, scans.size(), o.quantity, bound));
  }
  return scans;
}

std::vector<bool> non_dominated(const std::vector<Evaluation>& all, Quantity a, Quantity b) {
  std::vector<bool> out(all.size(), false);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!usable(all[i], a, b)) continue;
    const double ai = all[i].quantity(a), bi = all[i].quantity(b);
    out[i] = std::none_of(all.begin(), all.end(), [&](const Evaluation& e) {
      if (!usable(e, a, b)) return false;
      const double aj = e.quantity(a), bj = e.quantity(b);
      return aj <= ai && bj <= bi && (aj < ai || bj < bi);
    });
  }
  return out;
}

std::vector<std::size_t> pareto_front(const std::vector<Evaluation>& all, Quantity a, Quantity b) {
  const std::vector<bool> on = non_dominated(all, a, b);
  std::vector<std::size_t> front;
  std::set<std::vector<std::string>> seen;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (on[i] && seen.insert(all[i].values).second) front.push_back(i);
  }
  std::stable_sort(front.begin(), front.end(), [&](std::size_t i, std::size_t j) {
    const double ai = all[i].quantity(a), aj = all[j].quantity(a);
    return ai != aj ? ai < aj : all[i].quantity(b) < all[j].quantity(b);
  });
  return front;
}

std::vector<std::size_t> along_front(const std::vector<std::size_t>& front, std::size_t k) {
  const std::size_t n = std::min(k, front.size());
  if (n <= 1) return n == 1 ? std::vector<std::size_t>{front.front()} : std::vector<std::size_t>{};
  std::vector<std::size_t> out;
  const double span = static_cast<double>(front.size() - 1);
  for (std::size_t j = 0; j < n; ++j) {
    const auto i = static_cast<std::size_t>(
        std::lround(span * static_cast<double>(j) / static_cast<double>(n - 1)));
    out.push_back(front[i]);
  }
  return out;
}

}  // namespace gyrorig::design
