// The quintic Hermite interpolant (sim/src/hermite.cpp).
#include "../sim/src/hermite.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyrorig::sim {
namespace {

TEST(Hermite, ReproducesAnyQuinticExactly) {
  // p(t) = 1 - 2t + 0.5t^2 + 3t^3 - 1.5t^4 + 0.7t^5 on [0.3, 1.1].
  auto p = [](double t) {
    return Motion{
        1 - 2 * t + 0.5 * t * t + 3 * t * t * t - 1.5 * t * t * t * t + 0.7 * t * t * t * t * t,
        -2 + t + 9 * t * t - 6 * t * t * t + 3.5 * t * t * t * t,
        1 + 18 * t - 18 * t * t + 14 * t * t * t};
  };
  auto knot = [&](double t) {
    const Motion m = p(t);
    return Knot{t, m.q, m.u, m.a};
  };
  const Knot a = knot(0.3), b = knot(1.1);
  for (double t = 0.3; t <= 1.1; t += 0.05) {
    const Motion h = hermite5(a, b, t), e = p(t);
    EXPECT_NEAR(h.q, e.q, 1e-13);
    EXPECT_NEAR(h.u, e.u, 1e-12);
    EXPECT_NEAR(h.a, e.a, 1e-11);
  }
}

TEST(Hermite, MatchesBothEndsExactly) {
  const Knot a{2.0, 0.1, -0.3, 4.0}, b{2.01, 0.097, -0.25, 3.5};
  const Motion at_a = hermite5(a, b, a.t), at_b = hermite5(a, b, b.t);
  EXPECT_EQ(at_a.q, a.q);
  EXPECT_NEAR(at_a.u, a.u, 1e-13);
  EXPECT_NEAR(at_a.a, a.a, 1e-9);
  EXPECT_NEAR(at_b.q, b.q, 1e-16);
  EXPECT_NEAR(at_b.u, b.u, 1e-12);
  EXPECT_NEAR(at_b.a, b.a, 1e-9);
}

// On sin(t), halving h divides the mid-interval error by 2^6 in q, 2^5 in u, 2^4 in a.
TEST(Hermite, ConvergesAtSixthOrder) {
  auto err = [](double h) {
    const Knot a{0.4, std::sin(0.4), std::cos(0.4), -std::sin(0.4)};
    const Knot b{0.4 + h, std::sin(0.4 + h), std::cos(0.4 + h), -std::sin(0.4 + h)};
    const double t = 0.4 + 0.37 * h;
    const Motion m = hermite5(a, b, t);
    return std::array<double, 3>{std::abs(m.q - std::sin(t)), std::abs(m.u - std::cos(t)),
                                 std::abs(m.a + std::sin(t))};
  };
  const auto e1 = err(0.2), e2 = err(0.1);
  EXPECT_NEAR(std::log2(e1[0] / e2[0]), 6.0, 0.3);
  EXPECT_NEAR(std::log2(e1[1] / e2[1]), 5.0, 0.3);
  EXPECT_NEAR(std::log2(e1[2] / e2[2]), 4.0, 0.3);
}

}  // namespace
}  // namespace gyrorig::sim
