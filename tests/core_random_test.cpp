// Random streams (core/src/random.cpp): reproducible, independent per (seed, source, term)
// and per index, uniform integers and normals with the right distribution (moments and tail
// mass against the closed forms).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>

#include "gyrorig/core/random.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::core {
namespace {

TEST(RandomStream, SameSeedSameNumbersAndKnownFirstValue) {
  RandomStream a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
  // The engine is our own code, so streams are the same on every platform. SplitMix64 from
  // state 0 starts 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4 (Vigna's reference generator).
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
}

TEST(RandomStream, EveryTripleHasItsOwnSeed) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t s : {0ULL, 1ULL, 2ULL}) {
    for (const char* sensor : {"pot", "idg300_gyro_x", "idg300_gyro_y", "idg300_accel_x"}) {
      for (const char* term : {"white", "bias_instability", "rate_random_walk", "wiper"}) {
        seeds.insert(stream_seed(s, sensor, term));
      }
    }
  }
  EXPECT_EQ(seeds.size(), 3u * 4u * 4u);
  // Concatenation cannot collide: ("ab", "c") and ("a", "bc") differ.
  EXPECT_NE(stream_seed(1, "ab", "c"), stream_seed(1, "a", "bc"));
}

TEST(RandomStream, UniformInUnitInterval) {
  RandomStream r(7);
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Mean 1/2 with standard error sqrt(1/12 / n) = 6.5e-4: 5 sigma.
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12.0 / n));
}

TEST(RandomStream, NormalMomentsAndTails) {
  RandomStream r(2024);
  const int n = 2000000;
  double s1 = 0, s2 = 0, s4 = 0;
  int beyond2 = 0, beyond3 = 0, beyond_tail = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    beyond2 += std::fabs(x) > 2.0;
    beyond3 += std::fabs(x) > 3.0;
    beyond_tail += std::fabs(x) > 3.442619855899;  // the ziggurat's tail start
  }
  const double mean = s1 / n, var = s2 / n - mean * mean, m4 = s4 / n;
  // Standard errors: mean 1/sqrt(n) = 7e-4, variance sqrt(2/n) = 1e-3, fourth moment
  // sqrt((105 - 9) / n) = 7e-3; 5 sigma each.
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4, 3.0, 5.0 * std::sqrt(96.0 / n));
  // Tail masses erfc(k / sqrt 2), binomial standard errors, 5 sigma.
  for (auto [count, k] : {std::pair{beyond2, 2.0}, {beyond3, 3.0}, {beyond_tail, 3.442619855899}}) {
    const double p = std::erfc(k / std::sqrt(2.0));
    EXPECT_NEAR(static_cast<double>(count) / n, p, 5.0 * std::sqrt(p * (1 - p) / n)) << k;
  }
}

TEST(RandomStream, FillNormalScalesAndKeepsOrder) {
  RandomStream a(5), b(5);
  Eigen::VectorXd v(10);
  a.fill_normal(v, 2.5);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(v[i], 2.5 * b.normal());
}

// The normals themselves are part of every recorded output: the same seed must give the same
// numbers to the bit whichever way they are drawn (one at a time, filled, added), through the
// wedges and the tail too (585 of these million lie beyond the tail's start). The sum's bits
// were recorded at 8b2cbcc, before the ziggurat's common case was split from the rest.
TEST(RandomStream, NormalsKeepTheirRecordedValues) {
  constexpr int kDraws = 1000000;
  RandomStream one(42), filled(42), added(42);
  Eigen::VectorXd f(kDraws), a = Eigen::VectorXd::Constant(kDraws, 1.0);
  filled.fill_normal(f, 1.0);
  added.add_normal(a, 1.0);
  double sum = 0.0, tail = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double z = one.normal();
    ASSERT_EQ(f[i], z) << i;
    ASSERT_EQ(a[i], 1.0 + z) << i;
    sum += z;
    if (std::abs(z) > 3.442619855899) tail += 1.0;
  }
  EXPECT_EQ(tail, 585.0);
  EXPECT_EQ(sum, -0x1.273c1193c6ec4p+2);
}

// The FNV-1a test vectors (Fowler, Noll, Vo): a channel's name hashes the same everywhere.
TEST(RandomStream, NameHashIsFnv1a) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

// derive_seed(s, i) is the second output of SplitMix64 started at s ^ (c * (i + 1)): written
// out here from SplitMix64's definition, independently of random.cpp's expression.
TEST(RandomStream, DerivedSeedsFollowSplitMix) {
  const auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  for (std::uint64_t s : {0ULL, 1ULL, 0xdeadbeefULL}) {
    for (std::uint64_t i : {0ULL, 1ULL, 77ULL}) {
      const std::uint64_t start = s ^ (0xD1B54A32D192ED03ULL * (i + 1));
      EXPECT_EQ(derive_seed(s, i), mix(start + 2 * 0x9e3779b97f4a7c15ULL));
    }
  }
  std::set<std::uint64_t> seen;
  for (std::uint64_t i = 0; i < 1000; ++i) seen.insert(derive_seed(9, i));
  EXPECT_EQ(seen.size(), 1000u);
}

// below(n) is uniform on [0, n): chi-square of 20 000 draws over 7 cells, against its 99.9 %
// point (24.3 for 6 degrees of freedom); never n or above; 0 for n = 0.
TEST(RandomStream, BelowIsUniformAndInRange) {
  RandomStream r(3);
  const int n = 20000;
  std::array<int, 7> count{};
  for (int i = 0; i < n; ++i) {
    const auto k = r.below(7);
    ASSERT_LT(k, 7u);
    ++count[k];
  }
  double chi2 = 0.0;
  for (int c : count) chi2 += (c - n / 7.0) * (c - n / 7.0) / (n / 7.0);
  EXPECT_LT(chi2, 24.3);
  EXPECT_EQ(r.below(0), 0u);
  EXPECT_EQ(r.below(1), 0u);
}

// Box-Muller pairs: the second of a pair is the sine partner of the first, both built from
// the same two uniforms; moments against the standard normal's.
TEST(RandomStream, BoxMullerPairsAndMoments) {
  RandomStream a(8), b(8);
  BoxMullerNormal bm;
  const double u1 = b.uniform(), u2 = b.uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  EXPECT_DOUBLE_EQ(bm(a), r * std::cos(kTwoPi * u2));
  EXPECT_DOUBLE_EQ(bm(a), r * std::sin(kTwoPi * u2));
  const int n = 200000;
  double s1 = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = bm(a);
    s1 += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s1 / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(s2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
}

}  // namespace
}  // namespace gyrorig::core
