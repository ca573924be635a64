// The Sobol sequence (sweep/src/sobol_sequence.cpp) by the properties that define it: each
// coordinate's first 2^m points stratify [0, 1) into 2^m cells, the first two coordinates
// form (0, m, 2)-nets, no two coordinates are alike, and it integrates a smooth 32-dimensional
// product far better than random points would.
#include "gyrorig/sweep/sobol_sequence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

namespace gyrorig::sweep {
namespace {

std::vector<std::vector<double>> points(int dims, std::size_t n) {
  SobolSequence s(dims);
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(s.next());
  return out;
}

TEST(SobolSequence, FirstPointsOfTheFirstCoordinateAreVanDerCorputsInGrayOrder) {
  const auto p = points(1, 8);
  const double expected[] = {0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(p[static_cast<std::size_t>(i)][0], expected[i]);
}

TEST(SobolSequence, EveryCoordinateStratifiesEachPowerOfTwo) {
  const auto p = points(SobolSequence::kMaxDimensions, 1024);
  for (int m = 1; m <= 10; ++m) {
    const std::size_t n = std::size_t{1} << m;
    for (int j = 0; j < SobolSequence::kMaxDimensions; ++j) {
      std::set<long> cells;
      for (std::size_t i = 0; i < n; ++i) {
        cells.insert(static_cast<long>(std::floor(p[i][static_cast<std::size_t>(j)] * double(n))));
      }
      EXPECT_EQ(cells.size(), n) << "coordinate " << j << ", 2^" << m << " points";
    }
  }
}

TEST(SobolSequence, FirstTwoCoordinatesAreZeroMTwoNets) {
  const int m = 8;
  const auto p = points(2, std::size_t{1} << m);
  for (int k = 0; k <= m; ++k) {  // boxes 2^-k by 2^-(m-k): one point each
    std::set<std::pair<long, long>> boxes;
    for (const auto& x : p) {
      boxes.insert({static_cast<long>(std::floor(x[0] * std::ldexp(1.0, k))),
                    static_cast<long>(std::floor(x[1] * std::ldexp(1.0, m - k)))});
    }
    EXPECT_EQ(boxes.size(), std::size_t{1} << m) << k;
  }
}

TEST(SobolSequence, CoordinatesAreUncorrelatedAndIntegrateAProduct) {
  const int d = SobolSequence::kMaxDimensions;
  const std::size_t n = 4096;
  const auto p = points(d, n);
  for (int a = 0; a < d; ++a) {
    for (int b = a + 1; b < d; ++b) {
      double c = 0.0;
      for (const auto& x : p) {
        c += (x[static_cast<std::size_t>(a)] - 0.5) * (x[static_cast<std::size_t>(b)] - 0.5);
      }
      // Correlation: c / n / (1/12). Random points would scatter by 1/sqrt(n) = 0.016.
      EXPECT_LT(std::abs(12.0 * c / double(n)), 0.016) << a << ", " << b;
    }
  }
  // The integral of prod_j (1 + (x_j - 1/2)) over [0, 1]^32 is 1; its variance is
  // (13/12)^32 - 1 = 12.0, so random points would err by sqrt(12 / 4096) = 0.054.
  double mean = 0.0;
  for (const auto& x : p) {
    double f = 1.0;
    for (double xj : x) f *= 1.0 + (xj - 0.5);
    mean += f / double(n);
  }
  EXPECT_LT(std::abs(mean - 1.0), 0.0054);
}

TEST(SobolSequence, RefusesDimensionsItHasNoNumbersFor) {
  EXPECT_THROW(SobolSequence(0), std::invalid_argument);
  EXPECT_THROW(SobolSequence(SobolSequence::kMaxDimensions + 1), std::invalid_argument);
}

}  // namespace
}  // namespace gyrorig::sweep
