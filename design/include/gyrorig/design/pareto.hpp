#pragma once
// Two objectives (design_file.hpp, ObjectiveSpec::second): their Pareto front by an
// epsilon-constraint scan. The first objective is minimised alone, then the second alone, then
// the first again under bounds on the second spread evenly from the second's least value to its
// value at the first's optimum; each scan is the file's global then local NLopt search on the
// same seed, the bound a constraint like the file's (a penalty by its relative excess). A
// weighted sum would be simpler, but its minima lie only on the front's convex hull, and a front
// of stepped variables and choices is a staircase whose inner corners no weight reaches. The
// front is then every evaluation no other dominates, whichever scan (or profile) made it.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/design/model.hpp"
#include "gyrorig/design/search.hpp"

namespace gyrorig::design {

struct FrontScan {
  Quantity minimised = Quantity::kExpectedRmsErrorPct;
  std::optional<double> bound;  // on the second objective (an epsilon scan)
  SearchResult search;
  std::size_t best = 0;  // the evaluation whose penalised value was least
  bool found = false;    // that evaluation is feasible and within the bound
};

// The scans in order: the first objective alone, the second alone, then front_points - 1
// bounds from the second's least upwards (the last bound, its value at the first's optimum, is
// the first scan). Stops after the first scan when it found no feasible design (the advisor
// then refuses the file). `on_evaluation` runs after each evaluation (progress).
std::vector<FrontScan> scan_front(Model& model, const std::vector<double>& lo,
                                  const std::vector<double>& hi, const std::vector<double>& x0,
                                  const std::function<void()>& on_evaluation);

// By evaluation index: true where the evaluation is ok, feasible, not the base scene, finite
// in both objectives, and no other such evaluation is at least as low in both and lower in one.
std::vector<bool> non_dominated(const std::vector<Evaluation>& all, Quantity a, Quantity b);

// The front: the non-dominated designs, each once (its first evaluation), the lowest `a`
// first (so the highest `b` last), ties by `b` and then by index.
std::vector<std::size_t> pareto_front(const std::vector<Evaluation>& all, Quantity a, Quantity b);

// k designs spread evenly along a front, both ends among them, in the front's order.
std::vector<std::size_t> along_front(const std::vector<std::size_t>& front, std::size_t k);

}  // namespace gyrorig::design
