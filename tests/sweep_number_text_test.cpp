// Shortest round-trip number text (sweep/src/number_text.cpp).
#include "gyrorig/sweep/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gyrorig/core/random.hpp"

namespace gyrorig::sweep {
namespace {

TEST(NumberText, IsShortestAndReadsBackExactly) {
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(number_text(-40.0), "-40");
  EXPECT_EQ(number_text(1e-9), "1e-09");
  EXPECT_EQ(number_text(NAN), "nan");
  EXPECT_EQ(number_text(-INFINITY), "-inf");
  core::RandomStream rng(7);
  for (int i = 0; i < 1000; ++i) {
    const double v = (rng.uniform() - 0.5) * std::pow(10.0, rng.uniform() * 40.0 - 20.0);
    EXPECT_EQ(std::stod(number_text(v)), v);
  }
}

}  // namespace
}  // namespace gyrorig::sweep
