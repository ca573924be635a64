#pragma once
// Reproducible random numbers, the same on every platform: no std:: distributions, whose
// algorithms are implementation-defined. The engine is xoshiro256** seeded by SplitMix64.
// Every random source owns a stream whose seed derives from (a run's seed, names or indices),
// so adding a source never changes another's numbers, and a stream never depends on which
// thread or rank draws from it.
#include <Eigen/Core>
#include <cstdint>
#include <string_view>

namespace gyrorig::core {

// SplitMix64's finaliser (with its increment): a bijective 64-bit mix.
std::uint64_t splitmix64(std::uint64_t x);

// FNV-1a, 64 bits: a fixed hash of a name.
std::uint64_t fnv1a64(std::string_view s);

// The seed of one named stream: SplitMix64 chained over the run's seed and the FNV-1a hashes
// of the source's name and its error term.
std::uint64_t stream_seed(std::uint64_t seed, std::string_view source, std::string_view term);

// The seed of stream number `index` of `seed` (independent for every index).
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index);

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed);
  RandomStream(std::uint64_t seed, std::string_view source, std::string_view term)
      : RandomStream(stream_seed(seed, source, term)) {}

  std::uint64_t next_u64();
  double uniform();                      // [0, 1), 53 random bits
  std::uint64_t below(std::uint64_t n);  // uniform integer in [0, n), unbiased; 0 when n = 0
  double normal();                       // standard normal (ziggurat, 128 layers)
  // out[i] = sigma * normal(), in order.
  void fill_normal(Eigen::Ref<Eigen::VectorXd> out, double sigma);
  // x[i] += sigma * normal(), in order (the same numbers as fill_normal).
  void add_normal(Eigen::Ref<Eigen::VectorXd> x, double sigma);

 private:
  std::uint64_t s_[4];
};

// Standard normals in pairs by Box and Muller's transform of two uniforms. Slower than the
// ziggurat; kept because the calibration's bootstrap streams were drawn with it, and a
// stream must keep its numbers.
class BoxMullerNormal {
 public:
  double operator()(RandomStream& rng);

 private:
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace gyrorig::core
