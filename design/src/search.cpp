#include "gyrorig/design/search.hpp"

#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

namespace gyrorig::design {

std::string algorithm_problem(const std::string& name, bool global) {
  const char* examples = global ? "GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, GN_ESCH"
                                : "LN_BOBYQA, LN_COBYLA, LN_NELDERMEAD, LN_SBPLX";
  const auto a = nlopt_algorithm_from_string(name.c_str());
  if (static_cast<int>(a) < 0) {
    return "'" + name + "' is not an NLopt algorithm (e.g. " + examples + ")";
  }
  const std::string prefix = global ? "GN_" : "LN_";
  if (name.rfind(prefix, 0) != 0) {
    return "'" + name + "' is NLopt's, but the " + (global ? "global" : "local") +
           " stage takes a derivative-free " + (global ? "global (GN_)" : "local (LN_)") +
           " algorithm, e.g. " + examples;
  }
  // MLSL runs local searches of its own, which the file would have to name too.
  if (name.find("MLSL") != std::string::npos) {
    return "'" + name + "' needs a local algorithm of its own; name one of " +
           std::string(examples) + " (the local stage follows)";
  }
  return "";
}

namespace {

struct Stage {
  const SearchFunction* f = nullptr;
  const char* phase = "";
  std::exception_ptr error;
  nlopt::opt* opt = nullptr;
  SearchResult* best = nullptr;
};

double objective(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto* s = static_cast<Stage*>(data);
  try {
    std::vector<double> point(x, x + n);
    const double v = (*s->f)(point, s->phase);
    ++s->best->evaluations;
    if (s->best->x.empty() || v < s->best->value) {
      s->best->x = point;
      s->best->value = v;
    }
    return v;
  } catch (...) {
    // NLopt's wrapper would turn it into its own runtime_error: kept and rethrown whole.
    s->error = std::current_exception();
    s->opt->force_stop();
    return std::numeric_limits<double>::infinity();
  }
}

std::string run_stage(const SearchFunction& f, const char* phase, const SearchStage& stage,
                      const std::vector<double>& lo, const std::vector<double>& hi,
                      std::vector<double> x, std::uint64_t seed, SearchResult& best) {
  nlopt::opt opt(stage.algorithm.c_str(), static_cast<unsigned>(lo.size()));
  Stage s{&f, phase, nullptr, &opt, &best};
  opt.set_min_objective(objective, &s);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_maxeval(stage.evaluations);
  // Steps of a tenth of each range: the local stage's first simplex or trust region spans
  // the neighbouring stepped values rather than NLopt's guess from x.
  std::vector<double> dx(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) dx[i] = 0.1 * (hi[i] - lo[i]);
  opt.set_initial_step(dx);
  nlopt::srand(static_cast<unsigned long>(seed));
  double fx = 0.0;
  nlopt::result r = nlopt::FAILURE;
  try {
    r = opt.optimize(x, fx);
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::ROUNDOFF_LIMITED;  // the best point so far stands
  } catch (const nlopt::forced_stop&) {
    if (s.error) std::rethrow_exception(s.error);
    throw;
  }
  if (s.error) std::rethrow_exception(s.error);
  return nlopt_result_to_string(static_cast<nlopt_result>(r));
}

}  // namespace

SearchResult minimise(const SearchFunction& f, const std::vector<double>& lo,
                      const std::vector<double>& hi, const std::vector<double>& x0,
                      const SearchStage& global, const SearchStage& local, std::uint64_t seed) {
  if (lo.size() != hi.size() || lo.size() != x0.size() || lo.empty()) {
    throw std::invalid_argument("minimise: bounds and start of different dimensions");
  }
  SearchResult best;
  best.global_result = run_stage(f, "global", global, lo, hi, x0, seed, best);
  best.local_result = run_stage(f, "local", local, lo, hi, best.x, seed, best);
  return best;
}

}  // namespace gyrorig::design
