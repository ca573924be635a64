#include "gyrorig/design/advisor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/sweep/ranking.hpp"
#include "gyrorig/sweep/results.hpp"

namespace gyrorig::design {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kProfilePoints = 9;

// No evaluated design met the constraints: the constraint most of them miss, by its line.
[[noreturn]] void refuse_infeasible(const DesignSpec& spec, const std::vector<Evaluation>& all) {
  std::vector<std::size_t> missed(spec.constraints.size(), 0);
  std::size_t ok = 0;
  std::string reason;
  for (const auto& e : all) {
    if (!e.ok) {
      if (reason.empty()) reason = e.reason;
      continue;
    }
    ++ok;
    for (std::size_t c = 0; c < missed.size(); ++c) missed[c] += !(e.margins[c] >= 0.0);
  }
  if (ok == 0 || missed.empty()) {
    throw core::InputError(core::Where{spec.file, spec.variables.front().line, "variables"},
                           "no design the search tried could be simulated and calibrated (" +
                               std::to_string(all.size()) + " tried; the first: " + reason + ")");
  }
  const std::size_t c =
      static_cast<std::size_t>(std::max_element(missed.begin(), missed.end()) - missed.begin());
  const Constraint& k = spec.constraints[c];
  double nearest = -std::numeric_limits<double>::infinity(), value = kNaN;
  for (const auto& e : all) {
    if (e.ok && e.margins[c] > nearest) nearest = e.margins[c], value = e.quantity(k.quantity);
  }
  throw core::InputError(core::Where{spec.file, k.line, "constraints." + to_string(k.quantity)},
                         "no feasible design: " + std::to_string(missed[c]) + " of the " +
                             std::to_string(ok) +
                             " designs the search evaluated miss it, the nearest at " +
                             std::to_string(value) + " (loosen it or widen the variables' bounds)");
}

std::vector<double> profile_values(const Variable& v, double at) {
  std::vector<double> xs;
  if (v.kind != VariableKind::kContinuous) {
    const double s = v.kind == VariableKind::kChoice ? 1.0 : v.step;
    const auto n = static_cast<std::size_t>(std::floor((v.max - v.min) / s + 1e-9)) + 1;
    const std::size_t stride =
        n <= kProfilePoints ? 1 : (n + kProfilePoints - 2) / (kProfilePoints - 1);
    for (std::size_t i = 0; i < n; i += stride) xs.push_back(v.min + static_cast<double>(i) * s);
    xs.push_back(v.max);
  } else {
    for (std::size_t i = 0; i < kProfilePoints; ++i) {
      xs.push_back(v.min + (v.max - v.min) * static_cast<double>(i) / (kProfilePoints - 1));
    }
  }
  xs.push_back(at);
  for (auto& x : xs) x = v.snap(x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  return xs;
}

double objective_at(Model& m, std::vector<double> x, std::size_t i, double xi) {
  x[i] = xi;
  const Evaluation& e = m.evaluate(x, "sensitivity");
  return e.ok ? e.objective : kNaN;
}

double slope_at(Model& m, const std::vector<double>& x, std::size_t i) {
  const Variable& v = m.spec().variables[i];
  if (v.kind == VariableKind::kChoice) return kNaN;
  const double h = v.kind == VariableKind::kStepped ? v.step : 0.01 * (v.max - v.min);
  const double lo = std::max(v.min, x[i] - h), hi = std::min(v.max, x[i] + h);
  const double a = lo < x[i] ? v.snap(lo) : x[i];
  const double b = hi > x[i] ? v.snap(hi) : x[i];
  if (!(b > a)) return kNaN;
  return (objective_at(m, x, i, b) - objective_at(m, x, i, a)) / (b - a);
}

// The best feasible designs, distinct by their values, best first (earliest on a tie).
std::vector<std::size_t> top_designs(const std::vector<Evaluation>& all, std::size_t k) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].feasible && all[i].phase != "base") order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return all[a].objective < all[b].objective;
  });
  std::vector<std::size_t> top;
  std::set<std::vector<std::string>> seen;
  for (std::size_t i : order) {
    if (top.size() == k) break;
    if (seen.insert(all[i].values).second) top.push_back(i);
  }
  return top;
}

Confirmation confirm(const DesignSpec& spec, const Evaluation& e, const AdvisorOptions& o,
                     std::size_t& simulations) {
  const sweep::SweepPlan plan(design_sweep(spec, e.values, spec.seeds));
  sweep::RunOptions ro;
  ro.threads = o.threads;
  if (o.progress) {
    ro.progress = [&](double, std::size_t done) { o.progress("confirm", done, plan.cases()); };
  }
  const sweep::SweepRun run = sweep::run_sweep(plan, ro);
  simulations += run.simulations;
  Confirmation c;
  c.evaluation = e.index;
  c.measured = measured_errors(run.cases, spec.channel,
                               spec.encoder_reference ? "encoder.least_squares" : "least_squares");
  c.predicted_sd_pct = e.quantity(Quantity::kCombinedUncertaintyPct);
  c.predicted_rms_pct = e.quantity(Quantity::kExpectedRmsErrorPct);
  c.predicted_spread_pct = seed_spread_pct(e.budget);
  return c;
}

// The objective along each variable through the optimum, and its slope there.
void profile(Model& model, DesignResult& r) {
  const DesignSpec& spec = model.spec();
  const std::vector<double> best = model.evaluations()[r.optimum].x;
  r.profiles.clear();
  r.sensitivity.clear();
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    Profile p;
    p.variable = i;
    for (double xi : profile_values(spec.variables[i], best[i])) {
      std::vector<double> x = best;
      x[i] = xi;
      p.evaluations.push_back(model.evaluate(x, "profile").index);
    }
    r.profiles.push_back(std::move(p));
    r.sensitivity.push_back(slope_at(model, best, i));
  }
}

// The least objective over every evaluation so far (with two, the front's first).
std::size_t best_of_all(const Model& model, const DesignResult& r) {
  const DesignSpec& spec = model.spec();
  if (!spec.objective.second) return top_designs(model.evaluations(), 1).front();
  const auto front =
      pareto_front(model.evaluations(), spec.objective.quantity, *spec.objective.second);
  return front.empty() ? r.optimum : front.front();
}

// The search, one objective's or a front's; the designs to confirm, best first (or along the
// front from its lowest first objective).
std::vector<std::size_t> search(Model& model, const std::vector<double>& lo,
                                const std::vector<double>& hi, const std::vector<double>& x0,
                                const AdvisorOptions& o, DesignResult& r) {
  const DesignSpec& spec = model.spec();
  const std::size_t scans = spec.objective.second ? spec.objective.front_points + 1 : 1;
  const std::size_t budget = scans * (static_cast<std::size_t>(spec.global.evaluations) +
                                      static_cast<std::size_t>(spec.local.evaluations));
  const auto progress = [&] {
    if (o.progress) o.progress("search", model.evaluations().size(), budget);
  };
  if (!spec.objective.second) {
    const SearchFunction f = [&](const std::vector<double>& x, const char* phase) {
      const double v = model.evaluate(x, phase).penalised();
      progress();
      return v;
    };
    r.search = minimise(f, lo, hi, x0, {spec.global.name, spec.global.evaluations},
                        {spec.local.name, spec.local.evaluations}, spec.seed);
    return top_designs(model.evaluations(), spec.top);
  }
  r.scans = scan_front(model, lo, hi, x0, progress);
  r.search = r.scans.front().search;
  r.search.evaluations = 0;
  for (const auto& s : r.scans) r.search.evaluations += s.search.evaluations;
  // The scans' lowest first objective (the front's first) for the profiles; the front itself
  // is taken once they are in.
  const auto front =
      pareto_front(model.evaluations(), spec.objective.quantity, *spec.objective.second);
  return along_front(front, 1);
}

}  // namespace

const std::vector<std::string>& fixed_lines() {
  static const std::vector<std::string> n = {"eccentricity", "clock", "bandwidth_correction",
                                             "delay"};
  return n;
}

double seed_spread_pct(const calib::UncertaintyBudget& b) {
  double sum2 = 0.0;
  for (const auto& l : b.lines) {
    const auto& f = fixed_lines();
    if (std::find(f.begin(), f.end(), l.source) == f.end())
      sum2 += l.contribution_V_per_dps * l.contribution_V_per_dps;
  }
  return 100.0 * std::sqrt(sum2) / std::abs(b.kc_V_per_dps);
}

Measured measured_errors(const std::vector<sweep::CaseResult>& cases, const std::string& channel,
                         const std::string& method) {
  Measured m;
  m.seeds = cases.size();
  double sum2 = 0.0;
  for (const auto& c : cases) {
    double err = kNaN;
    for (const auto& ch : c.channels) {
      if (ch.channel != channel) continue;
      if (const auto* ls = sweep::find_method(&ch, method)) err = ls->relative_error_pct;
    }
    m.errors_pct.push_back(err);
    if (c.status == core::TrialStatus::kOk && std::isfinite(err)) ++m.ok, sum2 += err * err;
  }
  m.mean_err_pct = sweep::sample_mean(m.errors_pct);
  m.sd_pct = sweep::sample_sd(m.errors_pct);
  m.rms_pct = m.ok > 0 ? std::sqrt(sum2 / static_cast<double>(m.ok)) : kNaN;
  return m;
}

DesignResult run_design(const DesignSpec& spec, const AdvisorOptions& o) {
  Model model(spec);
  std::vector<double> lo, hi, x0;
  for (const auto& v : spec.variables) {
    lo.push_back(v.min);
    hi.push_back(v.max);
    x0.push_back(v.snap(0.5 * (v.min + v.max)));
  }
  DesignResult r;
  r.spec = spec;
  const auto top = search(model, lo, hi, x0, o, r);
  if (top.empty()) refuse_infeasible(spec, model.evaluations());
  r.optimum = top.front();
  profile(model, r);
  // A profile may find a better design than the search did (a search of tens of evaluations
  // stops short): the best of every evaluation is the optimum, and the profiles go through it
  // (twice more at most).
  for (int round = 0; round < 2; ++round) {
    const std::size_t best = best_of_all(model, r);
    if (model.evaluations()[best].values == model.evaluations()[r.optimum].values) break;
    r.optimum = best;
    profile(model, r);
  }
  std::vector<std::size_t> confirmed = top_designs(model.evaluations(), spec.top);
  if (spec.objective.second) {
    r.front = pareto_front(model.evaluations(), spec.objective.quantity, *spec.objective.second);
    confirmed = along_front(r.front, spec.top);
  }
  r.optimum = confirmed.front();
  const std::size_t base = model.evaluate_base().index;
  r.evaluations = model.evaluations();
  for (std::size_t i : confirmed)
    r.confirmed.push_back(confirm(spec, r.evaluations[i], o, r.simulations));
  r.base = confirm(spec, r.evaluations[base], o, r.simulations);
  r.simulations += model.simulations();
  return r;
}

}  // namespace gyrorig::design
