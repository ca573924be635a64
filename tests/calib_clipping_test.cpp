// Flat tops (calib/src/clipping.cpp): a decaying swing clipped at a rail is found with the
// count of samples at the rail computed here; the same swing unclipped, quantized by a
// 12-bit ADC, is not.
#include "gyrorig/calib/clipping.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyrorig::calib {
namespace {

constexpr double kLsb_V = 3.3 / 4096;

// 60 s of a 0.76 Hz swing decaying with zeta 0.009 around 1.5 V, 0.38 V peak, at 200 Hz,
// quantized to the ADC's step.
Eigen::VectorXd swing(double rail_high_V) {
  const double fs = 200.0, w = 2 * M_PI * 0.76, zeta = 0.009;
  Eigen::VectorXd v(12000);
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    const double t = static_cast<double>(k) / fs;
    const double x = 1.5 + 0.38 * std::exp(-zeta * w * t) * std::sin(w * t);
    v[k] = kLsb_V * std::round(std::min(x, rail_high_V) / kLsb_V);
  }
  return v;
}

TEST(Clipping, AnUnclippedDecayingSwingHasNoFlatTop) {
  const Clipping c = detect_clipping(swing(10.0), kLsb_V);
  EXPECT_FALSE(c.found()) << c.reason;
  EXPECT_EQ(c.last, -1);
}

TEST(Clipping, FindsTheRailWithEverySampleOnIt) {
  const double rail = 1.8;
  const Eigen::VectorXd v = swing(rail);
  const double level = kLsb_V * std::round(rail / kLsb_V);
  Eigen::Index at = 0, last = -1;
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    if (v[k] == level) {
      ++at;
      last = k;
    }
  }
  const Clipping c = detect_clipping(v, kLsb_V);
  ASSERT_TRUE(c.found());
  // The samples within 1.5 steps of the rail: the rail's own and the few just under it.
  EXPECT_GE(c.samples, at);
  EXPECT_LE(c.samples, at + 4 * c.runs);
  EXPECT_GE(c.last, last);  // every sample on the rail is before the fits begin
  // and what follows stays clear of it: nothing within 1.5 steps of the rail after c.last.
  EXPECT_LT(v.tail(v.size() - c.last - 1).maxCoeff(), level - 1.5 * kLsb_V);
  EXPECT_NE(c.reason.find("high flat top at 1.7999 V"), std::string::npos) << c.reason;
  EXPECT_EQ(c.reason.find("low"), std::string::npos) << c.reason;
}

}  // namespace
}  // namespace gyrorig::calib
