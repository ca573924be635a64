#include "gyrorig/calib/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gyrorig/calib/estimate.hpp"
#include "gyrorig/calib/stats.hpp"

namespace gyrorig::calib {
namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// GCC and Clang's 128-bit integer; __extension__ keeps -Wpedantic quiet about it.
__extension__ typedef unsigned __int128 u128;

}  // namespace

Rng::Rng(std::uint64_t seed) {
  std::uint64_t state = seed;
  for (auto& s : s_) s = splitmix64(state);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

std::uint64_t Rng::below(std::uint64_t n) {
  // Lemire's multiply-shift with rejection: unbiased and the same everywhere.
  if (n == 0) return 0;
  u128 m = static_cast<u128>(next()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<u128>(next()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0.0) u1 = uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * std::numbers::pi * u2);
}

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t state = seed ^ (0xD1B54A32D192ED03ULL * (stream + 1));
  splitmix64(state);
  return splitmix64(state);
}

Eigen::Index block_length(Eigen::Index n, double tau) {
  const double lo = std::cbrt(static_cast<double>(n));
  const double hi = std::max(1.0, static_cast<double>(n) / 10.0);
  const double L = std::clamp(3.0 * tau, lo, hi);
  return std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::ceil(L)));
}

void draw_block_starts(Rng& rng, Eigen::Index n, Eigen::Index L, std::vector<Eigen::Index>& out) {
  const Eigen::Index blocks = std::max<Eigen::Index>(1, n / L);
  const auto choices = static_cast<std::uint64_t>(n - L + 1);
  out.resize(static_cast<std::size_t>(blocks));
  for (auto& s : out) s = static_cast<Eigen::Index>(rng.below(choices));
}

BootstrapSpread summarize_replicates(const std::vector<double>& replicates) {
  BootstrapSpread s;
  if (replicates.size() < 2) return s;
  const Eigen::Map<const Eigen::VectorXd> r(replicates.data(),
                                            static_cast<Eigen::Index>(replicates.size()));
  s.std_error = std::sqrt(variance_of(r));
  s.p025 = quantile_of(replicates, 0.025);
  s.p975 = quantile_of(replicates, 0.975);
  return s;
}

Estimate normal_estimate(double value, double std_error, std::string uncertainty) {
  Estimate e;
  e.value = value;
  e.std_error = std_error;
  e.ci95_lo = value - kZ95 * std_error;
  e.ci95_hi = value + kZ95 * std_error;
  e.uncertainty = std::move(uncertainty);
  return e;
}

Estimate t_estimate(double value, double std_error, double dof, std::string uncertainty) {
  Estimate e = normal_estimate(value, std_error, std::move(uncertainty));
  e.dof = dof;
  const double k = student_t95(dof);
  e.ci95_lo = value - k * std_error;
  e.ci95_hi = value + k * std_error;
  return e;
}

}  // namespace gyrorig::calib
