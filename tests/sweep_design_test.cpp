// The design points (sweep/src/design.cpp): the grid crossed with each sample row, sample
// outer, and each value the distribution's text at the row's unit point.
#include "gyrorig/sweep/design.hpp"

#include <gtest/gtest.h>

namespace gyrorig::sweep {
namespace {

Distribution list(std::vector<std::string> v) {
  Distribution d;
  d.values = std::move(v);
  return d;
}

TEST(Design, SampleRowsCrossTheGrid) {
  SweepSpec s;
  s.grid = {{"a", 1, list({"1", "2"})}, {"b", 2, list({"x", "y", "z"})}};
  Distribution u;
  u.kind = DistributionKind::kUniform;
  u.a = 10.0;
  u.b = 20.0;
  s.sample.method = SampleMethod::kLhs;
  s.sample.count = 4;
  s.sample.seed = 2;
  s.sample.params = {{"c", 3, u}};
  const Design d = make_design(s);
  EXPECT_EQ(d.keys, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(d.points.size(), 24u);
  EXPECT_EQ(d.grid_points, 6u);
  EXPECT_EQ(d.sample_points, 4u);
  const UnitDesign lhs = latin_hypercube(4, 1, 2);
  for (std::size_t sr = 0; sr < 4; ++sr) {
    for (std::size_t g = 0; g < 6; ++g) {
      const auto& p = d.points[d.point(sr, g)];
      EXPECT_EQ(p[0], g / 3 == 0 ? "1" : "2");
      EXPECT_EQ(p[1], std::string(1, "xyz"[g % 3]));
      EXPECT_EQ(std::stod(p[2]), 10.0 + 10.0 * lhs[sr][0]);
    }
  }
}

TEST(Design, NoKeysIsOnePoint) {
  const Design d = make_design(SweepSpec{});
  ASSERT_EQ(d.points.size(), 1u);
  EXPECT_TRUE(d.points[0].empty());
}

}  // namespace
}  // namespace gyrorig::sweep
