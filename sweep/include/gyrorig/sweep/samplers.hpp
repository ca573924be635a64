#pragma once
// Design points in the unit cube [0, 1)^d, one column per parameter, mapped to values by each
// parameter's Distribution::value_at / text_at. Deterministic: the random ones draw from
// core::RandomStream streams of `seed` alone.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gyrorig::sweep {

using UnitDesign = std::vector<std::vector<double>>;  // rows x dimensions

// Every combination of sizes[0] x sizes[1] x ... value indices, the first key slowest (the
// order the keys are written in); one empty row for no keys.
std::vector<std::vector<std::size_t>> grid_indices(const std::vector<std::size_t>& sizes);

// Latin hypercube: n rows; each column puts one point in each of the n strata [k/n, (k+1)/n),
// at a uniform place inside it, the strata in a random order per column.
UnitDesign latin_hypercube(std::size_t n, std::size_t dimensions, std::uint64_t seed);

// Saltelli's scheme (Saltelli et al. 2010) on a 2d-dimensional Sobol sequence (point 0
// skipped): base rows A_j (the first d coordinates) and B_j (the last d), j < n. The design
// holds, for each j in turn, A_j, B_j, then AB_j^(i) for i < d (A_j with column i from B_j):
// n (d + 2) rows. Throws std::invalid_argument for d above SobolSequence's 32 / 2.
UnitDesign saltelli_design(std::size_t n, std::size_t dimensions);
// Where row (j, role) is: role 0 is A_j, 1 is B_j, 2 + i is AB_j^(i).
inline std::size_t saltelli_row(std::size_t j, std::size_t role, std::size_t dimensions) {
  return j * (dimensions + 2) + role;
}

// Morris's elementary effects (Morris 1991): `trajectories` one-at-a-time walks of d + 1
// points on a grid of `levels` levels (an even count >= 2), each step moving one coordinate,
// in a random order, by Delta = levels / (2 (levels - 1)) of the grid's span. The grid's level
// k maps to the unit point (k + 1/2) / levels, the centre of its quantile cell, so a normal
// or log-uniform parameter never lands on an infinite end.
struct MorrisDesign {
  UnitDesign rows;                        // trajectory t's point k is row t (d + 1) + k
  std::vector<std::vector<int>> moved;    // per trajectory, per step: which coordinate moved
  std::vector<std::vector<double>> step;  // the signed step, in grid units (+-Delta)
  std::size_t dimensions = 0;
};
MorrisDesign morris_design(std::size_t trajectories, std::size_t dimensions, int levels,
                           std::uint64_t seed);

}  // namespace gyrorig::sweep
