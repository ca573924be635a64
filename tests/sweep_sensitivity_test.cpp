// Sensitivity indices (sweep/src/sensitivity.cpp) on functions whose indices are known in
// closed form: the Ishigami function (a = 7, b = 0.1; Ishigami and Homma 1990, the values of
// Saltelli et al. 2008, "Global Sensitivity Analysis: the Primer") for Sobol's, a linear and an
// additive function for Morris's.
#include "gyrorig/sweep/sensitivity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace gyrorig::sweep {
namespace {

double ishigami(const std::vector<double>& u) {
  const double x1 = M_PI * (2.0 * u[0] - 1.0), x2 = M_PI * (2.0 * u[1] - 1.0),
               x3 = M_PI * (2.0 * u[2] - 1.0);
  return std::sin(x1) + 7.0 * std::sin(x2) * std::sin(x2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
}

// The closed forms: V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2, V1 = (1 + b pi^4/5)^2 / 2,
// V2 = a^2/8, V13 = b^2 pi^8 (1/18 - 1/50).
struct Ishigami {
  double v, s1, s2, st1, st3;
};
Ishigami ishigami_indices() {
  const double a = 7.0, b = 0.1, p4 = std::pow(M_PI, 4), p8 = std::pow(M_PI, 8);
  const double v = a * a / 8 + b * p4 / 5 + b * b * p8 / 18 + 0.5;
  const double v1 = 0.5 * (1 + b * p4 / 5) * (1 + b * p4 / 5), v2 = a * a / 8;
  const double v13 = b * b * p8 * (1.0 / 18 - 1.0 / 50);
  return {v, v1 / v, v2 / v, (v1 + v13) / v, v13 / v};
}

TEST(SobolIndices, IshigamiClosedForms) {
  const Ishigami e = ishigami_indices();
  // The published values this test's tolerance was set against.
  EXPECT_NEAR(e.s1, 0.314, 5e-4);
  EXPECT_NEAR(e.s2, 0.442, 5e-4);
  EXPECT_NEAR(e.st1, 0.558, 5e-4);
  EXPECT_NEAR(e.st3, 0.244, 5e-4);
}

TEST(SobolIndices, IshigamiWithinPointZeroFiveAndCoveredByTheIntervals) {
  const std::size_t n = 10000, d = 3;
  const UnitDesign x = saltelli_design(n, d);
  std::vector<double> y;
  for (const auto& row : x) y.push_back(ishigami(row));
  const SobolIndices s = sobol_indices(y, n, d, 200, 5);
  const Ishigami e = ishigami_indices();
  const double first[] = {e.s1, e.s2, 0.0};
  const double total[] = {e.st1, e.s2, e.st3};
  EXPECT_EQ(s.rows_used, n);
  EXPECT_NEAR(s.variance, e.v, 0.02 * e.v);
  for (std::size_t i = 0; i < d; ++i) {
    const auto& f = s.first_order[i];
    const auto& t = s.total[i];
    std::printf("x%zu: S = %.4f [%.4f, %.4f] (exact %.4f), ST = %.4f [%.4f, %.4f] (exact %.4f)\n",
                i + 1, f.value, f.ci95_lo, f.ci95_hi, first[i], t.value, t.ci95_lo, t.ci95_hi,
                total[i]);
    EXPECT_NEAR(f.value, first[i], 0.05);
    EXPECT_NEAR(t.value, total[i], 0.05);
    EXPECT_LE(f.ci95_lo, first[i]);
    EXPECT_GE(f.ci95_hi, first[i]);
    EXPECT_LE(t.ci95_lo, total[i]);
    EXPECT_GE(t.ci95_hi, total[i]);
    // An interval, not a point: the bootstrap saw the estimator's spread.
    EXPECT_GT(t.ci95_hi - t.ci95_lo, 1e-4);
  }
}

TEST(SobolIndices, FailedOutputsDropTheirBaseRow) {
  const std::size_t n = 512, d = 3;
  const UnitDesign x = saltelli_design(n, d);
  std::vector<double> y;
  for (const auto& row : x) y.push_back(ishigami(row));
  y[saltelli_row(7, 3, d)] = NAN;
  EXPECT_EQ(sobol_indices(y, n, d, 0, 1).rows_used, n - 1);
  EXPECT_THROW(sobol_indices(y, n + 1, d, 0, 1), std::invalid_argument);
}

TEST(MorrisIndices, LinearFunctionHasItsSlopesAsEffects) {
  // y = sum c_i u_i, u the unit point: a step of Delta grid units moves u by Delta (p-1)/p, so
  // every effect is c_i (p - 1) / p exactly and sigma is 0.
  const std::size_t d = 4;
  const int p = 6;
  const double c[] = {5.0, -1.0, 0.0, 2.5};
  const MorrisDesign m = morris_design(30, d, p, 2);
  std::vector<double> y;
  for (const auto& u : m.rows) {
    double s = 0.0;
    for (std::size_t i = 0; i < d; ++i) s += c[i] * u[i];
    y.push_back(s);
  }
  const auto idx = morris_indices(m, y);
  for (std::size_t i = 0; i < d; ++i) {
    EXPECT_NEAR(idx[i].mu, c[i] * (p - 1) / p, 1e-9);
    EXPECT_NEAR(idx[i].mu_star, std::abs(c[i]) * (p - 1) / p, 1e-9);
    EXPECT_NEAR(idx[i].sigma, 0.0, 1e-9);
    EXPECT_EQ(idx[i].effects, 30u);
  }
}

TEST(MorrisIndices, RanksKnownEffectsAndSeesNonlinearity) {
  // u0 enters through a steep quadratic, u1 linearly with a smaller slope, u2 not at all,
  // u3 only with u0: mu* ranks u0 > u1 > u3 > u2, and the nonlinear ones have sigma > 0.
  const std::size_t d = 4;
  const MorrisDesign m = morris_design(40, d, 4, 9);
  std::vector<double> y;
  for (const auto& u : m.rows) y.push_back(8.0 * u[0] * u[0] + 2.0 * u[1] + 1.0 * u[0] * u[3]);
  const auto idx = morris_indices(m, y);
  EXPECT_GT(idx[0].mu_star, idx[1].mu_star);
  EXPECT_GT(idx[1].mu_star, idx[3].mu_star);
  EXPECT_GT(idx[3].mu_star, idx[2].mu_star);
  EXPECT_EQ(idx[2].mu_star, 0.0);
  EXPECT_GT(idx[0].sigma, 0.1);
  EXPECT_NEAR(idx[1].sigma, 0.0, 1e-9);
  EXPECT_GT(idx[3].sigma, 0.0);
}

}  // namespace
}  // namespace gyrorig::sweep
