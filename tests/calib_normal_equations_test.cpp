// The normal equations and everything built on them do not depend on the CPU's cache sizes,
// which Eigen reads at run time to block its matrix products (docs/reliability.md: the same
// binary must write the same calibration.json on every x86-64 machine).
#include "normal_equations.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "calib_synthetic.hpp"
#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::calib {
namespace {

// Cache sizes as the CPUs we have seen report them (L1 data, L2, L3): the lab machine's
// 48 KiB L1, the other EPYC's 32 KiB, and a small and a large one.
const std::ptrdiff_t kCaches[][3] = {{49152, 1048576, 532676608},
                                     {32768, 524288, 33554432},
                                     {16384, 262144, 8388608},
                                     {65536, 2097152, 268435456}};

class CacheSizes : public ::testing::Test {
 protected:
  void TearDown() override { Eigen::setCpuCacheSizes(l1_, l2_, l3_); }
  std::ptrdiff_t l1_ = Eigen::l1CacheSize(), l2_ = Eigen::l2CacheSize(), l3_ = Eigen::l3CacheSize();
};

Eigen::MatrixXd tall(Eigen::Index n, Eigen::Index k) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> z;
  Eigen::MatrixXd X(n, k);
  for (Eigen::Index j = 0; j < k; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) X(i, j) = z(rng) + 0.1 * static_cast<double>(j);
  }
  return X;
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

TEST(NormalEquations, AgreeWithLongDoubleSums) {
  const Eigen::MatrixXd X = tall(6778, 4);
  const Eigen::VectorXd y = X.col(1) * 0.3 + X.col(2);
  const Eigen::MatrixXd G = gram(X);
  const Eigen::VectorXd b = cross(X, y);
  for (Eigen::Index i = 0; i < 4; ++i) {
    long double yi = 0.0L;
    for (Eigen::Index r = 0; r < X.rows(); ++r) yi += static_cast<long double>(X(r, i)) * y(r);
    // n rounding errors of eps/2 each at most, on sums of |terms| no larger than n * 20.
    EXPECT_NEAR(b(i), static_cast<double>(yi), 6778 * 20 * 1.2e-16);
    for (Eigen::Index j = 0; j < 4; ++j) {
      long double s = 0.0L;
      for (Eigen::Index r = 0; r < X.rows(); ++r) {
        s += static_cast<long double>(X(r, i)) * X(r, j);
      }
      EXPECT_NEAR(G(i, j), static_cast<double>(s), 6778 * 20 * 1.2e-16);
      EXPECT_EQ(bits(G(i, j)), bits(G(j, i)));
    }
  }
}

// The cause, shown: Eigen's own product of a tall matrix changes its last bits with the
// cache sizes (if a later Eigen stops doing so, this test says the guard is no longer needed).
TEST_F(CacheSizes, ChangeTheLastBitsOfEigensMatrixProduct) {
  const Eigen::MatrixXd X = tall(6778, 4);
  std::vector<Eigen::MatrixXd> products;
  for (const auto& c : kCaches) {
    Eigen::setCpuCacheSizes(c[0], c[1], c[2]);
    products.push_back(X.transpose() * X);
  }
  bool any_differs = false;
  for (const auto& p : products) any_differs = any_differs || p != products.front();
  EXPECT_TRUE(any_differs);
}

// A fingerprint of every number calibrate() reports that comes through a tall fit.
std::vector<std::uint64_t> fingerprint(const CalibrationResult& r) {
  std::vector<double> v{r.release_t_s, r.peak_rate_dps};
  for (const double c : r.pot.coefficients) v.push_back(c);
  for (const auto& g : r.gyros) {
    for (const ScaleEstimate* e :
         {&g.histogram_mode, &g.least_squares, &g.total_least_squares, &g.integrated}) {
      v.insert(v.end(), {e->value, e->std_error, e->ci95_lo, e->ci95_hi});
    }
    v.insert(v.end(), {g.zero_bias_V.value, g.zero_bias_V.std_error, g.deming_lambda,
                       g.nonlinearity.cubic_V_per_dps3, g.nonlinearity.cubic_t_value,
                       g.nonlinearity.slope_shift_pct, g.nonlinearity.correction.factor,
                       g.nonlinearity.correction.rel_std, g.residuals.explained_fraction});
    for (const auto& t : g.residuals.terms) v.insert(v.end(), {t.coefficient, t.t_value});
  }
  std::vector<std::uint64_t> out;
  for (const double x : v) out.push_back(bits(x));
  return out;
}

TEST_F(CacheSizes, DoNotChangeOneBitOfTheCalibration) {
  test::SyntheticSpec spec;
  spec.gyros[0].cubic_V_per_dps3 = 1.7e-10;  // a bend for the cubic fit to find
  const auto syn = test::make_synthetic(spec, 3);
  std::vector<std::vector<std::uint64_t>> prints;
  for (const auto& c : kCaches) {
    Eigen::setCpuCacheSizes(c[0], c[1], c[2]);
    prints.push_back(fingerprint(calibrate(syn.input, CalibrationOptions{})));
  }
  for (std::size_t k = 1; k < prints.size(); ++k) EXPECT_EQ(prints[k], prints[0]) << k;
}

}  // namespace
}  // namespace gyrorig::calib
