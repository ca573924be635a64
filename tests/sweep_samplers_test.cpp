// The samplers (sweep/src/samplers.cpp): the grid's order, the Latin hypercube's strata,
// Saltelli's block structure and Morris's one-at-a-time steps.
#include "gyrorig/sweep/samplers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace gyrorig::sweep {
namespace {

TEST(Grid, IsTheCrossProductFirstKeySlowest) {
  const auto g = grid_indices({2, 3});
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g[0], (std::vector<std::size_t>{0, 0}));
  EXPECT_EQ(g[1], (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(g[3], (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(g[5], (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(grid_indices({}).size(), 1u);
}

TEST(LatinHypercube, PutsOnePointInEachStratumOfEachColumn) {
  const std::size_t n = 50, d = 4;
  const UnitDesign x = latin_hypercube(n, d, 3);
  ASSERT_EQ(x.size(), n);
  for (std::size_t j = 0; j < d; ++j) {
    std::set<long> strata;
    for (const auto& row : x) {
      EXPECT_GE(row[j], 0.0);
      EXPECT_LT(row[j], 1.0);
      strata.insert(static_cast<long>(std::floor(row[j] * double(n))));
    }
    EXPECT_EQ(strata.size(), n);
  }
  EXPECT_EQ(latin_hypercube(n, d, 3), x);  // deterministic from its seed
  EXPECT_NE(latin_hypercube(n, d, 4), x);
  // The columns are shuffled independently: not the same order in two columns.
  bool differ = false;
  for (std::size_t k = 0; k < n; ++k) {
    differ = differ || std::floor(x[k][0] * double(n)) != std::floor(x[k][1] * double(n));
  }
  EXPECT_TRUE(differ);
}

TEST(Saltelli, AbTakesOneColumnFromB) {
  const std::size_t n = 16, d = 3;
  const UnitDesign x = saltelli_design(n, d);
  ASSERT_EQ(x.size(), n * (d + 2));
  for (std::size_t j = 0; j < n; ++j) {
    const auto& a = x[saltelli_row(j, 0, d)];
    const auto& b = x[saltelli_row(j, 1, d)];
    for (std::size_t i = 0; i < d; ++i) {
      const auto& ab = x[saltelli_row(j, 2 + i, d)];
      for (std::size_t k = 0; k < d; ++k) EXPECT_EQ(ab[k], k == i ? b[k] : a[k]);
    }
    // Point 1 of every Sobol sequence is (1/2, ..., 1/2): A_0 = B_0, harmless to the estimators.
    if (j > 0) {
      EXPECT_NE(a, b);
    }
  }
  EXPECT_THROW(saltelli_design(4, 17), std::invalid_argument);
}

TEST(Morris, EachStepMovesOneCoordinateByDelta) {
  const std::size_t r = 20, d = 5;
  const int levels = 4;
  const MorrisDesign m = morris_design(r, d, levels, 11);
  ASSERT_EQ(m.rows.size(), r * (d + 1));
  const double delta_unit = (4.0 / (2.0 * 3.0)) * 3.0 / 4.0;  // Delta in grid units, to [0, 1)
  for (std::size_t t = 0; t < r; ++t) {
    std::set<int> moved(m.moved[t].begin(), m.moved[t].end());
    EXPECT_EQ(moved.size(), d);  // every coordinate once
    for (std::size_t k = 0; k < d; ++k) {
      const auto& before = m.rows[t * (d + 1) + k];
      const auto& after = m.rows[t * (d + 1) + k + 1];
      for (std::size_t i = 0; i < d; ++i) {
        const double change = after[i] - before[i];
        if (static_cast<int>(i) == m.moved[t][k]) {
          EXPECT_NEAR(std::abs(change), delta_unit, 1e-12);
          EXPECT_EQ(change > 0, m.step[t][k] > 0);
        } else {
          EXPECT_EQ(change, 0.0);
        }
        EXPECT_GT(after[i], 0.0);
        EXPECT_LT(after[i], 1.0);
      }
    }
  }
  EXPECT_THROW(morris_design(2, 2, 3, 1), std::invalid_argument);
}

}  // namespace
}  // namespace gyrorig::sweep
