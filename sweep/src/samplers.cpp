#include "gyrorig/sweep/samplers.hpp"

#include <numeric>
#include <stdexcept>

#include "gyrorig/core/random.hpp"
#include "gyrorig/sweep/sobol_sequence.hpp"

namespace gyrorig::sweep {

std::vector<std::vector<std::size_t>> grid_indices(const std::vector<std::size_t>& sizes) {
  std::size_t total = 1;
  for (auto s : sizes) total *= s;
  std::vector<std::vector<std::size_t>> out(total, std::vector<std::size_t>(sizes.size()));
  for (std::size_t r = 0; r < total; ++r) {
    std::size_t rest = r;
    for (std::size_t k = sizes.size(); k-- > 0;) {
      out[r][k] = rest % sizes[k];
      rest /= sizes[k];
    }
  }
  return out;
}

namespace {

// Fisher-Yates on 0 ... n - 1.
std::vector<std::size_t> permutation(std::size_t n, core::RandomStream& rng) {
  std::vector<std::size_t> p(n);
  std::iota(p.begin(), p.end(), std::size_t{0});
  for (std::size_t i = n; i > 1; --i) std::swap(p[i - 1], p[rng.below(i)]);
  return p;
}

}  // namespace

UnitDesign latin_hypercube(std::size_t n, std::size_t dimensions, std::uint64_t seed) {
  UnitDesign rows(n, std::vector<double>(dimensions));
  for (std::size_t j = 0; j < dimensions; ++j) {
    core::RandomStream rng(core::derive_seed(core::stream_seed(seed, "sweep", "lhs"), j));
    const auto strata = permutation(n, rng);
    for (std::size_t k = 0; k < n; ++k) {
      rows[k][j] = (static_cast<double>(strata[k]) + rng.uniform()) / static_cast<double>(n);
    }
  }
  return rows;
}

UnitDesign saltelli_design(std::size_t n, std::size_t dimensions) {
  if (2 * dimensions > static_cast<std::size_t>(SobolSequence::kMaxDimensions)) {
    throw std::invalid_argument("Saltelli's scheme here takes at most " +
                                std::to_string(SobolSequence::kMaxDimensions / 2) + " parameters");
  }
  const std::size_t d = dimensions;
  SobolSequence sobol(static_cast<int>(2 * d));
  sobol.next();  // the origin
  UnitDesign rows;
  rows.reserve(n * (d + 2));
  for (std::size_t j = 0; j < n; ++j) {
    const auto& p = sobol.next();
    const std::vector<double> a(p.begin(), p.begin() + static_cast<long>(d));
    const std::vector<double> b(p.begin() + static_cast<long>(d), p.end());
    rows.push_back(a);
    rows.push_back(b);
    for (std::size_t i = 0; i < d; ++i) {
      rows.push_back(a);
      rows.back()[i] = b[i];
    }
  }
  return rows;
}

MorrisDesign morris_design(std::size_t trajectories, std::size_t dimensions, int levels,
                           std::uint64_t seed) {
  if (levels < 2 || levels % 2 != 0) {
    throw std::invalid_argument("Morris levels must be an even number >= 2");
  }
  const auto p = static_cast<double>(levels);
  const double delta = p / (2.0 * (p - 1.0));  // in units of the grid's span [0, 1]
  MorrisDesign m;
  m.dimensions = dimensions;
  const auto to_unit = [&](double x) { return (x * (p - 1.0) + 0.5) / p; };
  for (std::size_t t = 0; t < trajectories; ++t) {
    core::RandomStream rng(core::derive_seed(core::stream_seed(seed, "sweep", "morris"), t));
    std::vector<double> x(dimensions);
    for (auto& xi : x)
      xi = static_cast<double>(rng.below(static_cast<std::uint64_t>(levels))) / (p - 1.0);
    std::vector<double> unit(dimensions);
    for (std::size_t i = 0; i < dimensions; ++i) unit[i] = to_unit(x[i]);
    m.rows.push_back(unit);
    std::vector<int> moved;
    std::vector<double> steps;
    for (std::size_t i : permutation(dimensions, rng)) {
      const bool up_ok = x[i] + delta <= 1.0 + 1e-12, down_ok = x[i] - delta >= -1e-12;
      const bool up = up_ok && (!down_ok || rng.below(2) == 1);
      const double s = up ? delta : -delta;
      x[i] += s;
      unit[i] = to_unit(x[i]);
      m.rows.push_back(unit);
      moved.push_back(static_cast<int>(i));
      steps.push_back(s);
    }
    m.moved.push_back(std::move(moved));
    m.step.push_back(std::move(steps));
  }
  return m;
}

}  // namespace gyrorig::sweep
