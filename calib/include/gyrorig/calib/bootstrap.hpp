#pragma once
// Deterministic resampling: a seeded generator whose output is the same on every platform
// (no std:: distributions, whose algorithms are implementation-defined), and the
// moving-block bootstrap that keeps the serial correlation of residuals inside each block.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "gyrorig/core/random.hpp"

namespace gyrorig::calib {

// The bootstrap's stream: core's engine, with Box-Muller normals (the draws every interval
// gyrorig has published was made with; a stream keeps its numbers).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  std::uint64_t next() { return engine_.next_u64(); }
  double uniform() { return engine_.uniform(); }                     // [0, 1)
  std::uint64_t below(std::uint64_t n) { return engine_.below(n); }  // [0, n), unbiased
  double normal() { return normal_(engine_); }                       // standard normal

 private:
  core::RandomStream engine_;
  core::BoxMullerNormal normal_;
};

// A derived seed for stream `stream` of `seed`, so each channel and method draws its own
// independent numbers whatever order they run in.
using core::derive_seed;

// Block length for a moving-block bootstrap of n correlated samples whose integrated
// autocorrelation time is tau (samples): long enough to hold the correlation (3 tau), never
// shorter than n^(1/3) (the rate-optimal order for the variance), never longer than n / 10.
Eigen::Index block_length(Eigen::Index n, double tau);

// Start indices of the floor(n / L) blocks of one moving-block replicate: each uniform in
// [0, n - L].
void draw_block_starts(Rng& rng, Eigen::Index n, Eigen::Index L, std::vector<Eigen::Index>& out);

// Summary of bootstrap replicates of one estimate.
struct BootstrapSpread {
  double std_error = 0.0;  // standard deviation of the replicates
  double p025 = 0.0;       // percentile interval, for reference
  double p975 = 0.0;
};
BootstrapSpread summarize_replicates(const std::vector<double>& replicates);

}  // namespace gyrorig::calib
