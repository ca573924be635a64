#pragma once
// Sensitivity indices from a sampled design's outputs: Sobol's first-order and total indices
// on Saltelli's scheme (samplers.hpp's saltelli_design) with bootstrap 95 % intervals, and
// Morris's elementary effects (mu, mu*, sigma) on morris_design's trajectories. Outputs that
// are NaN (a failed case) drop their whole base row or elementary effect.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gyrorig/sweep/samplers.hpp"

namespace gyrorig::sweep {

struct IndexEstimate {
  double value = 0.0;
  double ci95_lo = 0.0, ci95_hi = 0.0;  // bootstrap percentile interval
};

struct SobolIndices {
  std::vector<IndexEstimate> first_order;  // Saltelli 2010: mean(f(B) (f(AB_i) - f(A))) / V
  std::vector<IndexEstimate> total;        // Jansen: mean((f(A) - f(AB_i))^2) / 2 / V
  double variance = 0.0;                   // V: of f(A) and f(B) together
  std::size_t rows_used = 0;               // base rows j with every output finite
};

// `y` in saltelli_design's order (n base rows, d parameters). The bootstrap resamples the base
// rows with replacement `replicates` times (from core::RandomStream(seed)). Throws
// std::invalid_argument when y's size is not n (d + 2).
SobolIndices sobol_indices(const std::vector<double>& y, std::size_t n, std::size_t dimensions,
                           int replicates, std::uint64_t seed);

struct MorrisIndex {
  double mu = 0.0;       // mean elementary effect
  double mu_star = 0.0;  // mean |elementary effect| (Campolongo et al. 2007)
  double sigma = 0.0;    // standard deviation of the effects (n - 1)
  std::size_t effects = 0;
};

// One index per parameter; an elementary effect is (y after - y before) / step, the step in
// grid units. Throws std::invalid_argument when y does not match the design.
std::vector<MorrisIndex> morris_indices(const MorrisDesign& design, const std::vector<double>& y);

}  // namespace gyrorig::sweep
