// The chi-square CDF and quantiles (validate/src/chi_square.cpp) against closed forms and
// published table values, the band the NEES criterion judges with.
#include "gyrorig/validate/chi_square.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyrorig::validate {
namespace {

TEST(ChiSquare, CdfOfTwoDegreesIsTheExponential) {
  // chi-square(2) is the exponential with mean 2: F(x) = 1 - exp(-x / 2).
  for (double x : {0.01, 0.5, 1.0, 3.0, 10.0, 40.0}) {
    EXPECT_NEAR(chi_square_cdf(x, 2.0), 1.0 - std::exp(-x / 2.0), 1e-13) << x;
  }
}

TEST(ChiSquare, CdfOfOneDegreeIsTheNormalsTwoSidedMass) {
  // chi-square(1) is Z^2: F(x) = erf(sqrt(x / 2)).
  for (double x : {0.001, 0.2, 1.0, 3.841458820694124, 9.0}) {
    EXPECT_NEAR(chi_square_cdf(x, 1.0), std::erf(std::sqrt(x / 2.0)), 1e-13) << x;
  }
}

TEST(ChiSquare, QuantilesMatchTheTables) {
  // NIST/SEMATECH e-Handbook, Table 1.3.6.7.4 (upper and lower critical values).
  EXPECT_NEAR(chi_square_quantile(0.975, 1), 5.023886, 1e-6);
  EXPECT_NEAR(chi_square_quantile(0.025, 1), 0.000982, 1e-6);
  EXPECT_NEAR(chi_square_quantile(0.975, 20), 34.169607, 1e-5);
  EXPECT_NEAR(chi_square_quantile(0.025, 20), 9.590777, 1e-5);
  EXPECT_NEAR(chi_square_quantile(0.975, 100), 129.561197, 1e-4);
  EXPECT_NEAR(chi_square_quantile(0.025, 100), 74.221927, 1e-4);
  // The median of chi-square(2) is 2 ln 2.
  EXPECT_NEAR(chi_square_quantile(0.5, 2), 2.0 * std::log(2.0), 1e-10);
}

TEST(ChiSquare, QuantileInvertsTheCdf) {
  for (double dof : {1.0, 3.0, 20.0, 500.0}) {
    for (double p : {0.001, 0.025, 0.5, 0.975, 0.999}) {
      EXPECT_NEAR(chi_square_cdf(chi_square_quantile(p, dof), dof), p, 1e-10) << dof << " " << p;
    }
  }
}

TEST(ChiSquare, RefusesArgumentsOutsideTheDomain) {
  EXPECT_THROW(chi_square_quantile(0.0, 3), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(0.5, 0), std::invalid_argument);
}

}  // namespace
}  // namespace gyrorig::validate
