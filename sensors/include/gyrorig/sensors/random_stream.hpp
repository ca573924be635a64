#pragma once
// Reproducible random numbers. Every random source (one error term of one sensor) owns a
// stream seeded from (scene seed, sensor name, error term), so adding a sensor or a term never
// changes another's numbers, and the numbers do not depend on the standard library: the engine
// is xoshiro256** seeded by SplitMix64, normals come from a ziggurat on its raw output.
#include <Eigen/Core>
#include <cstdint>
#include <string_view>

namespace gyrorig::sensors {

// SplitMix64's finaliser: a bijective 64-bit mix.
std::uint64_t splitmix64(std::uint64_t x);

// The seed of one stream: SplitMix64 chained over the scene seed and the FNV-1a hashes of the
// sensor name and the error term.
std::uint64_t stream_seed(std::uint64_t scene_seed, std::string_view sensor, std::string_view term);

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed);
  RandomStream(std::uint64_t scene_seed, std::string_view sensor, std::string_view term)
      : RandomStream(stream_seed(scene_seed, sensor, term)) {}

  std::uint64_t next_u64();
  double uniform();  // [0, 1), 53 random bits
  double normal();   // standard normal (ziggurat, 128 layers)
  // out[i] = sigma * normal(), in order.
  void fill_normal(Eigen::Ref<Eigen::VectorXd> out, double sigma);
  // x[i] += sigma * normal(), in order (the same numbers as fill_normal).
  void add_normal(Eigen::Ref<Eigen::VectorXd> x, double sigma);

 private:
  std::uint64_t s_[4];
};

}  // namespace gyrorig::sensors
