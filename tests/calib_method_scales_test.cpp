// The one list of methods by name: each name points at its own field (a swapped pair would
// put one method's Kc under another's name in every table that reads it), the order is the
// list's, and a name that is none of them finds nothing.
#include "gyrorig/calib/method_scales.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace gyrorig::calib {
namespace {

TEST(MethodScales, EachNamePointsAtItsOwnField) {
  GyroCalibration g;
  g.histogram_mode.value = 1.0;
  g.least_squares.value = 2.0;
  g.total_least_squares.value = 3.0;
  g.integrated.value = 4.0;
  g.anharmonic.value = 5.0;
  const auto scales = method_scales(g);
  ASSERT_EQ(scales.size(), kScaleMethods.size());
  std::set<std::string> seen;
  for (std::size_t i = 0; i < scales.size(); ++i) {
    EXPECT_STREQ(scales[i].first, kScaleMethods[i]);
    EXPECT_EQ(scales[i].second->value, static_cast<double>(i + 1)) << scales[i].first;
    seen.insert(scales[i].first);
  }
  EXPECT_EQ(seen.size(), kScaleMethods.size());  // no name twice
  EXPECT_EQ(method_scale(g, "least_squares"), &g.least_squares);
  EXPECT_EQ(method_scale(g, "anharmonic"), &g.anharmonic);
  EXPECT_EQ(method_scale(g, "camera"), nullptr);
  EXPECT_EQ(method_scale(g, ""), nullptr);
}

TEST(MethodScales, AMutableGyroGivesFieldsToWrite) {
  GyroCalibration g;
  *method_scale(g, "integrated") = ScaleEstimate{};
  method_scale(g, "integrated")->value = 7.5;
  EXPECT_EQ(g.integrated.value, 7.5);
  const GyroCalibration& c = g;
  static_assert(std::is_same_v<decltype(method_scale(c, "x")), const ScaleEstimate*>);
}

}  // namespace
}  // namespace gyrorig::calib
