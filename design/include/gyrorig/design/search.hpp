#pragma once
// The search of a design space with NLopt: a derivative-free global algorithm over the box of
// the variables' bounds, then a derivative-free local one from the best point it found, each
// held to its number of evaluations. The function is any f(x) (the model's penalised
// objective, or a closed form in the tests); NLopt's stochastic algorithms draw from
// nlopt::srand(seed), set before each stage, so one seed gives one sequence of points.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gyrorig::design {

// Empty when `name` is an NLopt algorithm the search can run as its global stage (a GN_ one)
// or local stage (an LN_ one); else why not, naming a few that are.
std::string algorithm_problem(const std::string& name, bool global);

struct SearchStage {
  std::string algorithm;
  int evaluations = 0;
};

struct SearchResult {
  std::vector<double> x;                    // the best point either stage evaluated
  double value = 0.0;                       // f there
  int evaluations = 0;                      // f's calls over both stages
  std::string global_result, local_result;  // NLopt's result codes, e.g. "MAXEVAL_REACHED"
};

// `phase` is "global" or "local": the stage that asks, so a caller can label its records.
using SearchFunction = std::function<double(const std::vector<double>& x, const char* phase)>;

// Minimises f over [lo, hi] (lo < hi per coordinate), starting the global stage at x0 (inside
// the box). Exceptions f throws pass through (core::Interrupted among them).
SearchResult minimise(const SearchFunction& f, const std::vector<double>& lo,
                      const std::vector<double>& hi, const std::vector<double>& x0,
                      const SearchStage& global, const SearchStage& local, std::uint64_t seed);

}  // namespace gyrorig::design
