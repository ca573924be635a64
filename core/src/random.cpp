#include "gyrorig/core/random.hpp"

#include <array>
#include <cmath>

#include "gyrorig/core/units.hpp"

namespace gyrorig::core {

namespace {

// GCC and Clang's 128-bit integer; __extension__ keeps -Wpedantic quiet about it.
__extension__ typedef unsigned __int128 u128;

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// Marsaglia and Tsang's ziggurat in Doornik's 128-layer form for the unnormalised density
// f(x) = exp(-x^2 / 2): layer i spans [0, x[i]]; r = 3.4426... is the start of the tail and
// v the common area of each layer. The tables are built once, from these two constants.
constexpr int kLayers = 128;
constexpr double kTailStart = 3.442619855899;
constexpr double kLayerArea = 9.91256303526217e-3;

struct ZigguratTables {
  std::array<double, kLayers + 1> x{};
  std::array<double, kLayers> ratio{};
  ZigguratTables() {
    double f = std::exp(-0.5 * kTailStart * kTailStart);
    x[0] = kLayerArea / f;  // the base layer's rectangle plus the tail, as one layer
    x[1] = kTailStart;
    x[kLayers] = 0.0;
    for (int i = 2; i < kLayers; ++i) {
      x[i] = std::sqrt(-2.0 * std::log(kLayerArea / x[i - 1] + f));
      f = std::exp(-0.5 * x[i] * x[i]);
    }
    for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};

const ZigguratTables& tables() {
  static const ZigguratTables t;
  return t;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t stream_seed(std::uint64_t seed, std::string_view source, std::string_view term) {
  std::uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ fnv1a64(source));
  // A separator keeps ("ab", "c") and ("a", "bc") apart.
  h = splitmix64(h ^ 0x5bd1e9955bd1e995ULL);
  return splitmix64(h ^ fnv1a64(term));
}

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index) {
  // The second output of a SplitMix64 sequence started at a per-index offset of the seed.
  const std::uint64_t state = seed ^ (0xD1B54A32D192ED03ULL * (index + 1));
  return splitmix64(state + 0x9e3779b97f4a7c15ULL);
}

RandomStream::RandomStream(std::uint64_t seed) {
  // SplitMix64 fills xoshiro's state, as its authors recommend; it is never all zero.
  std::uint64_t z = seed;
  for (auto& s : s_) {
    s = splitmix64(z);
    z += 0x9e3779b97f4a7c15ULL;
  }
}

std::uint64_t RandomStream::next_u64() {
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

double RandomStream::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

std::uint64_t RandomStream::below(std::uint64_t n) {
  // Lemire's multiply-shift with rejection: unbiased and the same everywhere.
  if (n == 0) return 0;
  u128 m = static_cast<u128>(next_u64()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<u128>(next_u64()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

namespace {

// What the ziggurat does when the draw r misses its layer's rectangle (2.8 % of the draws): the
// tail or the wedge, then fresh draws until one is accepted. Out of line, so that the common
// case below inlines into the loops that fill whole noise streams.
[[gnu::noinline]] double normal_beyond_rectangle(RandomStream& rng, const ZigguratTables& z,
                                                 std::uint64_t r) {
  for (;; r = rng.next_u64()) {
    // Top 53 bits: a uniform in [-1, 1); the low 7 (disjoint) bits: the layer.
    const double u = static_cast<double>(r >> 11) * 0x1.0p-52 - 1.0;
    const int i = static_cast<int>(r & 0x7f);
    if (std::fabs(u) < z.ratio[i]) return u * z.x[i];
    if (i == 0) {
      // The tail beyond r, by Marsaglia's exponential rejection; uniforms kept off 0.
      double a = 0.0, b = 0.0;
      do {
        a = -std::log(1.0 - rng.uniform()) / kTailStart;
        b = -std::log(1.0 - rng.uniform());
      } while (2.0 * b < a * a);
      return u < 0.0 ? -(kTailStart + a) : kTailStart + a;
    }
    // The wedge between layer i's rectangle and the curve.
    const double x = u * z.x[i];
    const double f0 = std::exp(-0.5 * (z.x[i] * z.x[i] - x * x));
    const double f1 = std::exp(-0.5 * (z.x[i + 1] * z.x[i + 1] - x * x));
    if (f1 + rng.uniform() * (f0 - f1) < 1.0) return x;
  }
}

// One standard normal: the draw inside its layer's rectangle, or the rest above. The same
// draws in the same order whichever way it is reached.
inline double ziggurat_normal(RandomStream& rng, const ZigguratTables& z) {
  const std::uint64_t r = rng.next_u64();
  const double u = static_cast<double>(r >> 11) * 0x1.0p-52 - 1.0;
  const int i = static_cast<int>(r & 0x7f);
  if (std::fabs(u) < z.ratio[i]) return u * z.x[i];
  return normal_beyond_rectangle(rng, z, r);
}

}  // namespace

double RandomStream::normal() { return ziggurat_normal(*this, tables()); }

void RandomStream::fill_normal(Eigen::Ref<Eigen::VectorXd> out, double sigma) {
  const ZigguratTables& z = tables();
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = sigma * ziggurat_normal(*this, z);
}

void RandomStream::add_normal(Eigen::Ref<Eigen::VectorXd> x, double sigma) {
  const ZigguratTables& z = tables();
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += sigma * ziggurat_normal(*this, z);
}

double BoxMullerNormal::operator()(RandomStream& rng) {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u1 = rng.uniform();
  while (u1 <= 0.0) u1 = rng.uniform();
  const double u2 = rng.uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(kTwoPi * u2);
  has_spare_ = true;
  return r * std::cos(kTwoPi * u2);
}

}  // namespace gyrorig::core
