// The distributions (calib/src/distributions.cpp, Boost.Math) against closed forms and
// tables to 1e-12 relative: Student's t for the intervals, the chi-square for validate's
// NEES band, the normal for the sweep's normal draws.
#include "gyrorig/calib/distributions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace gyrorig::calib {
namespace {

// Student's t against closed forms, to 1e-12 relative: one degree of freedom is the Cauchy,
// q = tan(pi (p - 1/2)); two have q = (2p - 1) / sqrt(2 p (1 - p)); four have
// q = 2 sqrt(cos(acos(sqrt(a)) / 3) / sqrt(a) - 1), a = 4 p (1 - p), for p > 1/2; three
// have the CDF 1/2 + (t / (sqrt(3) (1 + t^2 / 3)) + atan(t / sqrt(3))) / pi.
TEST(Quantiles, StudentTQuantilesAgainstClosedForms) {
  const double pi = std::acos(-1.0);
  for (double p : {0.6, 0.9, 0.975, 0.995, 0.9999}) {
    const double cauchy = std::tan(pi * (p - 0.5));
    EXPECT_NEAR(student_t_quantile(p, 1), cauchy, 1e-12 * cauchy) << p;
    const double two = (2.0 * p - 1.0) / std::sqrt(2.0 * p * (1.0 - p));
    EXPECT_NEAR(student_t_quantile(p, 2), two, 1e-12 * two) << p;
    const double a = 4.0 * p * (1.0 - p);
    const double four =
        2.0 * std::sqrt(std::cos(std::acos(std::sqrt(a)) / 3.0) / std::sqrt(a) - 1.0);
    EXPECT_NEAR(student_t_quantile(p, 4), four, 1e-12 * four) << p;
    EXPECT_NEAR(student_t_quantile(1.0 - p, 4), -four, 1e-12 * four) << p;
    // Three: one Newton step on the closed-form CDF moves the quantile by < 1e-12 of itself.
    const double t = student_t_quantile(p, 3), r3 = std::sqrt(3.0);
    const double cdf = 0.5 + (t / (r3 * (1.0 + t * t / 3.0)) + std::atan(t / r3)) / pi;
    const double density = 6.0 * r3 / (pi * std::pow(3.0 + t * t, 2));
    EXPECT_LT(std::abs((cdf - p) / density), 1e-12 * t) << p;
  }
}

// The normal quantile against erfc, relative to 1e-12 through one Newton step, tails included.
TEST(Quantiles, NormalQuantileInvertsErfc) {
  const double pi = std::acos(-1.0);
  for (double p : {1e-300, 1e-12, 0.001, 0.025, 0.3, 0.6, 0.975, 0.999, 1.0 - 1e-12}) {
    const double x = normal_quantile(p);
    const double cdf = 0.5 * std::erfc(-x / std::sqrt(2.0));
    const double density = std::exp(-0.5 * x * x) / std::sqrt(2.0 * pi);
    EXPECT_LT(std::abs((cdf - p) / density), 1e-12 * std::abs(x)) << p;
  }
  EXPECT_EQ(normal_quantile(0.5), 0.0);
}

// Outside the domain Boost.Math's throwing policy reports it: no NaN interval.
TEST(Quantiles, QuantilesRefuseArgumentsOutsideTheDomain) {
  EXPECT_THROW(normal_quantile(0.0), std::domain_error);
  EXPECT_THROW(normal_quantile(1.0), std::domain_error);
  EXPECT_THROW(normal_quantile(std::nan("")), std::domain_error);
  EXPECT_THROW(student_t_quantile(0.975, 0.0), std::domain_error);
  EXPECT_THROW(student_t_quantile(0.975, -1.0), std::domain_error);
  EXPECT_THROW(student_t_quantile(0.975, std::nan("")), std::domain_error);
  EXPECT_THROW(student_t_quantile(1.5, 5), std::domain_error);
  EXPECT_THROW(student_t_quantile(0.0, 5), std::domain_error);
}

// Chi-square with an even dof = 2k is a Poisson tail: F(x) = 1 - e^(-x/2) sum_{j<k} (x/2)^j / j!,
// density e^(-x/2) (x/2)^(k-1) / (2 (k-1)!). Summed in logs so dof 100 keeps its digits.
double even_cdf_complement(double x, int dof) {
  double term = 1.0, sum = 1.0;
  for (int j = 1; j < dof / 2; ++j) sum += term *= 0.5 * x / j;
  return std::exp(-0.5 * x) * sum;
}
double even_density(double x, int dof) {
  const int k = dof / 2;
  return std::exp(-0.5 * x + (k - 1) * std::log(0.5 * x) - std::lgamma(k)) / 2.0;
}

TEST(ChiSquare, CdfOfTwoDegreesIsTheExponential) {
  // chi-square(2) is the exponential with mean 2: F(x) = 1 - exp(-x / 2).
  for (double x : {0.01, 0.5, 1.0, 3.0, 10.0, 40.0}) {
    const double f = -std::expm1(-x / 2.0);
    EXPECT_NEAR(chi_square_cdf(x, 2.0), f, 1e-12 * f) << x;
  }
}

TEST(ChiSquare, CdfOfOneDegreeIsTheNormalsTwoSidedMass) {
  // chi-square(1) is Z^2: F(x) = erf(sqrt(x / 2)).
  for (double x : {0.001, 0.2, 1.0, 3.841458820694124, 9.0}) {
    const double f = std::erf(std::sqrt(x / 2.0));
    EXPECT_NEAR(chi_square_cdf(x, 1.0), f, 1e-12 * f) << x;
  }
}

TEST(ChiSquare, QuantilesOfEvenDegreesInvertThePoissonTail) {
  // dof 2: the exponential's quantile -2 ln(1 - p).
  for (double p : {0.001, 0.025, 0.5, 0.975, 0.999}) {
    const double q = -2.0 * std::log1p(-p);
    EXPECT_NEAR(chi_square_quantile(p, 2), q, 1e-12 * q) << p;
  }
  // Any even dof: one Newton step on the closed form moves the quantile by less than 1e-12
  // of itself.
  for (int dof : {4, 20, 100, 400}) {
    for (double p : {0.0005, 0.025, 0.5, 0.975, 0.9995}) {
      const double q = chi_square_quantile(p, dof);
      const double step = ((1.0 - p) - even_cdf_complement(q, dof)) / even_density(q, dof);
      EXPECT_LT(std::abs(step), 1e-12 * q) << dof << " " << p;
    }
  }
}

TEST(ChiSquare, QuantilesMatchTheTables) {
  // NIST/SEMATECH e-Handbook, Table 1.3.6.7.4 (upper and lower critical values, 3 decimals).
  EXPECT_NEAR(chi_square_quantile(0.975, 1), 5.023886, 1e-6);
  EXPECT_NEAR(chi_square_quantile(0.025, 1), 0.000982, 1e-6);
  EXPECT_NEAR(chi_square_quantile(0.975, 20), 34.169607, 1e-5);
  EXPECT_NEAR(chi_square_quantile(0.025, 20), 9.590777, 1e-5);
  EXPECT_NEAR(chi_square_quantile(0.975, 100), 129.561197, 1e-4);
  EXPECT_NEAR(chi_square_quantile(0.025, 100), 74.221927, 1e-4);
}

TEST(ChiSquare, QuantileInvertsTheCdf) {
  for (double dof : {1.0, 3.0, 20.0, 500.0, 5000.0}) {
    for (double p : {0.001, 0.025, 0.5, 0.975, 0.999}) {
      EXPECT_NEAR(chi_square_cdf(chi_square_quantile(p, dof), dof), p, 1e-13) << dof << " " << p;
    }
  }
}

TEST(ChiSquare, RefusesArgumentsOutsideTheDomain) {
  EXPECT_THROW(chi_square_quantile(0.0, 3), std::domain_error);
  EXPECT_THROW(chi_square_quantile(1.0, 3), std::domain_error);
  EXPECT_THROW(chi_square_quantile(0.5, 0), std::domain_error);
  EXPECT_THROW(chi_square_quantile(std::nan(""), 3), std::domain_error);
  EXPECT_THROW(chi_square_cdf(1.0, 0), std::domain_error);
  EXPECT_THROW(chi_square_cdf(std::nan(""), 3), std::domain_error);
}

}  // namespace
}  // namespace gyrorig::calib
