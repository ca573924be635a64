// Distributions (sweep/src/distributions.cpp): what each form reads to, the checks that refuse
// a bad one with its file, line and key, and the inverse CDFs against their closed forms.
#include "gyrorig/sweep/distributions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/scene_error_of.hpp"

namespace gyrorig::sweep {
namespace {

using testing::scene_error_of;

// The distribution written under `key:` on the third line of a small document.
Distribution read(const std::string& text) {
  const YAML::Node doc = YAML::Load("# a sweep\nparams:\n  k: " + text + "\n");
  return read_distribution(doc["params"]["k"], "s.yaml", "params.k");
}

std::string error_of(const std::string& text) {
  return scene_error_of([&] { read(text); });
}

TEST(Distributions, ListKeepsItsValuesAsWritten) {
  const Distribution d = read("[0.1, 0.2, cylinder]");
  EXPECT_TRUE(d.discrete());
  EXPECT_EQ(d.values, (std::vector<std::string>{"0.1", "0.2", "cylinder"}));
  // u in [k/3, (k+1)/3) picks value k.
  EXPECT_EQ(d.text_at(0.0), "0.1");
  EXPECT_EQ(d.text_at(0.34), "0.2");
  EXPECT_EQ(d.text_at(0.999), "cylinder");
  EXPECT_DOUBLE_EQ(d.value_at(0.5), 0.2);
}

TEST(Distributions, LinearRangeHitsBothEndsExactly) {
  const Distribution d = read("{from: -20, to: -60, count: 5}");
  ASSERT_EQ(d.values.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(std::stod(d.values[static_cast<std::size_t>(i)]), -20.0 - 10.0 * i);
  }
  // Shortest round-trip text: a third of the way is not written with 17 digits.
  EXPECT_EQ(read("{from: 0, to: 1, count: 11}").values[3], "0.3");
  EXPECT_EQ(read("{from: 2, to: 2, count: 1}").values, std::vector<std::string>{"2"});
}

TEST(Distributions, ContinuousOnesAreTheirInverseCdf) {
  const Distribution u = read("{uniform: [2, 6]}");
  EXPECT_DOUBLE_EQ(u.value_at(0.25), 3.0);
  const Distribution lu = read("{log_uniform: [0.001, 0.1]}");
  EXPECT_NEAR(lu.value_at(0.5), std::sqrt(0.001 * 0.1), 1e-15);  // the geometric mean
  EXPECT_NEAR(lu.value_at(0.0), 0.001, 1e-18);
  const Distribution n = read("{normal: [0.002, 0.0001]}");
  EXPECT_NEAR(n.value_at(0.5), 0.002, 1e-18);
  EXPECT_NEAR(n.value_at(0.975), 0.002 + 1.959963984540054 * 0.0001, 1e-16);
  EXPECT_TRUE(std::isfinite(n.value_at(0.0)));  // the end is kept off infinity
  EXPECT_EQ(u.text_at(0.25), "3");
}

TEST(Distributions, InverseNormalCdfInvertsErfc) {
  for (double p : {1e-300, 1e-12, 0.001, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.97575, 0.999, 1 - 1e-12}) {
    const double x = inverse_normal_cdf(p);
    const double back = 0.5 * std::erfc(-x / std::sqrt(2.0));
    EXPECT_NEAR(back / p, 1.0, 1e-13) << p;
  }
  EXPECT_NEAR(inverse_normal_cdf(0.975), 1.959963984540054, 1e-14);
  EXPECT_EQ(inverse_normal_cdf(0.5), 0.0);
  EXPECT_TRUE(std::isinf(inverse_normal_cdf(0.0)));
}

TEST(Distributions, BadOnesAreRefusedWithTheirLineAndKey) {
  EXPECT_EQ(error_of("[]"), "s.yaml:3: params.k: the list of values is empty: give at least one");
  EXPECT_NE(
      error_of("{from: 1, to: 2, count: 0}").find("s.yaml:3: params.k.count: must be between 1"),
      std::string::npos);
  EXPECT_NE(error_of("{from: 1, to: 1, count: 3}").find("s.yaml:3: params.k: from equals to"),
            std::string::npos);
  EXPECT_NE(error_of("{uniform: [2, 1]}").find("params.k.uniform: expected a < b"),
            std::string::npos);
  EXPECT_NE(error_of("{uniform: [1, 1]}").find("expected a < b"), std::string::npos);
  EXPECT_NE(error_of("{log_uniform: [0, 1]}").find("log_uniform needs 0 < a < b"),
            std::string::npos);
  EXPECT_NE(error_of("{normal: [1, 0]}").find("standard deviation must be > 0"), std::string::npos);
  EXPECT_NE(error_of("{normal: [1, -1]}").find("standard deviation must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of("{uniform: [0, .inf]}").find("must be a finite number"), std::string::npos);
  EXPECT_NE(error_of("[1, .nan]").find("must be a finite number"), std::string::npos);
  EXPECT_NE(error_of("{gamma: [1, 2]}").find("unknown distribution"), std::string::npos);
  EXPECT_NE(error_of("{from: 1, to: 2, count: 2, step: 1}").find("params.k.step: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("{uniform: [1, 2], uniform: [3, 4]}").find("given twice"), std::string::npos);
  EXPECT_NE(error_of("{uniform: [1, 2, 3]}").find("expected [a, b]"), std::string::npos);
  EXPECT_NE(error_of("~").find("is empty"), std::string::npos);
  EXPECT_NE(error_of("{from: 1, to: 2}").find("a range needs 'count'"), std::string::npos);
}

}  // namespace
}  // namespace gyrorig::sweep
