#include "gyrorig/sweep/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gyrorig/core/random.hpp"

namespace gyrorig::sweep {

namespace {

// The indices from the base rows `rows` (indices into the design's base rows, repeats allowed).
void estimate(const std::vector<double>& y, const std::vector<std::size_t>& rows, std::size_t d,
              std::vector<double>& first, std::vector<double>& total, double& variance) {
  const auto n = static_cast<double>(rows.size());
  double mean = 0.0;
  for (auto j : rows) mean += y[saltelli_row(j, 0, d)] + y[saltelli_row(j, 1, d)];
  mean /= 2.0 * n;
  double var = 0.0;
  for (auto j : rows) {
    for (std::size_t role : {0, 1}) {
      const double e = y[saltelli_row(j, role, d)] - mean;
      var += e * e;
    }
  }
  variance = var / (2.0 * n - 1.0);
  first.assign(d, 0.0);
  total.assign(d, 0.0);
  for (std::size_t i = 0; i < d; ++i) {
    double s = 0.0, t = 0.0;
    for (auto j : rows) {
      const double fa = y[saltelli_row(j, 0, d)], fb = y[saltelli_row(j, 1, d)];
      const double fab = y[saltelli_row(j, 2 + i, d)];
      s += fb * (fab - fa);
      t += (fa - fab) * (fa - fab);
    }
    first[i] = variance > 0.0 ? s / n / variance : 0.0;
    total[i] = variance > 0.0 ? t / (2.0 * n) / variance : 0.0;
  }
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

}  // namespace

SobolIndices sobol_indices(const std::vector<double>& y, std::size_t n, std::size_t dimensions,
                           int replicates, std::uint64_t seed) {
  const std::size_t d = dimensions;
  if (y.size() != n * (d + 2)) {
    throw std::invalid_argument("sobol_indices: expected n (d + 2) outputs");
  }
  std::vector<std::size_t> rows;
  for (std::size_t j = 0; j < n; ++j) {
    bool finite = true;
    for (std::size_t r = 0; r < d + 2; ++r)
      finite = finite && std::isfinite(y[saltelli_row(j, r, d)]);
    if (finite) rows.push_back(j);
  }
  SobolIndices out;
  out.rows_used = rows.size();
  out.first_order.resize(d);
  out.total.resize(d);
  if (rows.size() < 2) return out;
  std::vector<double> first, total;
  estimate(y, rows, d, first, total, out.variance);
  std::vector<std::vector<double>> boot_first(d), boot_total(d);
  core::RandomStream rng(core::stream_seed(seed, "sweep", "sobol_bootstrap"));
  std::vector<std::size_t> resampled(rows.size());
  for (int b = 0; b < replicates; ++b) {
    for (auto& r : resampled) r = rows[rng.below(rows.size())];
    std::vector<double> bf, bt;
    double bv = 0.0;
    estimate(y, resampled, d, bf, bt, bv);
    for (std::size_t i = 0; i < d; ++i) {
      boot_first[i].push_back(bf[i]);
      boot_total[i].push_back(bt[i]);
    }
  }
  for (std::size_t i = 0; i < d; ++i) {
    out.first_order[i].value = first[i];
    out.total[i].value = total[i];
    if (replicates > 0) {
      out.first_order[i].ci95_lo = percentile(boot_first[i], 0.025);
      out.first_order[i].ci95_hi = percentile(boot_first[i], 0.975);
      out.total[i].ci95_lo = percentile(boot_total[i], 0.025);
      out.total[i].ci95_hi = percentile(boot_total[i], 0.975);
    }
  }
  return out;
}

std::vector<MorrisIndex> morris_indices(const MorrisDesign& design, const std::vector<double>& y) {
  const std::size_t d = design.dimensions;
  if (y.size() != design.rows.size() || design.moved.size() * (d + 1) != y.size()) {
    throw std::invalid_argument("morris_indices: outputs do not match the design");
  }
  std::vector<std::vector<double>> effects(d);
  for (std::size_t t = 0; t < design.moved.size(); ++t) {
    for (std::size_t k = 0; k < d; ++k) {
      const double before = y[t * (d + 1) + k], after = y[t * (d + 1) + k + 1];
      if (!std::isfinite(before) || !std::isfinite(after)) continue;
      const auto i = static_cast<std::size_t>(design.moved[t][k]);
      effects[i].push_back((after - before) / design.step[t][k]);
    }
  }
  std::vector<MorrisIndex> out(d);
  for (std::size_t i = 0; i < d; ++i) {
    const auto& e = effects[i];
    MorrisIndex& m = out[i];
    m.effects = e.size();
    if (e.empty()) continue;
    for (double x : e) {
      m.mu += x / static_cast<double>(e.size());
      m.mu_star += std::abs(x) / static_cast<double>(e.size());
    }
    double ss = 0.0;
    for (double x : e) ss += (x - m.mu) * (x - m.mu);
    m.sigma = e.size() > 1 ? std::sqrt(ss / static_cast<double>(e.size() - 1)) : 0.0;
  }
  return out;
}

}  // namespace gyrorig::sweep
