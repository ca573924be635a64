// NLopt's search on closed forms whose optimum is known, its determinism and its errors.
#include "gyrorig/design/search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "gyrorig/core/error.hpp"

namespace gyrorig::design {
namespace {

// A bowl with its minimum 0.25 at (0.3, -0.7), off the box's centre and off DIRECT's thirds.
double bowl(const std::vector<double>& x) {
  return 0.25 + std::pow(x[0] - 0.3, 2) + 2.0 * std::pow(x[1] + 0.7, 2);
}

TEST(DesignSearch, FindsTheKnownOptimumOfAClosedForm) {
  int calls = 0;
  const SearchFunction f = [&](const std::vector<double>& x, const char*) {
    ++calls;
    return bowl(x);
  };
  const SearchResult r =
      minimise(f, {-1, -1}, {1, 1}, {0, 0}, {"GN_DIRECT_L", 60}, {"LN_BOBYQA", 60}, 1);
  EXPECT_NEAR(r.x[0], 0.3, 1e-4);
  EXPECT_NEAR(r.x[1], -0.7, 1e-4);
  EXPECT_NEAR(r.value, 0.25, 1e-8);
  EXPECT_EQ(r.evaluations, calls);
  EXPECT_LE(calls, 120);  // each stage held to its evaluations
}

TEST(DesignSearch, TheLocalStageStartsFromTheGlobalsBest) {
  std::vector<std::string> phases;
  std::vector<double> first_local;
  const SearchFunction f = [&](const std::vector<double>& x, const char* phase) {
    if (std::string(phase) == "local" && first_local.empty()) first_local = x;
    phases.push_back(phase);
    return bowl(x);
  };
  const SearchResult r =
      minimise(f, {-1, -1}, {1, 1}, {0, 0}, {"GN_DIRECT_L", 20}, {"LN_NELDERMEAD", 20}, 1);
  ASSERT_FALSE(first_local.empty());
  EXPECT_EQ(phases.front(), "global");
  EXPECT_EQ(phases.back(), "local");
  // The local stage improves on the 20 global evaluations.
  EXPECT_LT(r.value, bowl(first_local));
}

TEST(DesignSearch, AStochasticAlgorithmRepeatsItsPointsForOneSeed) {
  const auto points = [](std::uint64_t seed) {
    std::vector<double> xs;
    const SearchFunction f = [&](const std::vector<double>& x, const char*) {
      xs.insert(xs.end(), x.begin(), x.end());
      return bowl(x);
    };
    minimise(f, {-1, -1}, {1, 1}, {0, 0}, {"GN_CRS2_LM", 30}, {"LN_SBPLX", 10}, seed);
    return xs;
  };
  EXPECT_EQ(points(5), points(5));
  EXPECT_NE(points(5), points(6));
}

TEST(DesignSearch, AnErrorOfTheFunctionPassesThroughWhole) {
  const SearchFunction f = [](const std::vector<double>&, const char*) -> double {
    throw core::InputError(core::Where{"d.yaml", 3, "variables.x"}, "refused");
  };
  try {
    minimise(f, {0}, {1}, {0.5}, {"GN_DIRECT_L", 5}, {"LN_NELDERMEAD", 5}, 1);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "d.yaml:3: variables.x: refused");
  }
}

TEST(DesignSearch, NamesTheAlgorithmsEachStageTakes) {
  EXPECT_EQ(algorithm_problem("GN_DIRECT_L", true), "");
  EXPECT_EQ(algorithm_problem("LN_COBYLA", false), "");
  EXPECT_NE(algorithm_problem("GN_NOPE", true).find("is not an NLopt algorithm"),
            std::string::npos);
  EXPECT_NE(algorithm_problem("LN_BOBYQA", true).find("global (GN_)"), std::string::npos);
  EXPECT_NE(algorithm_problem("GN_DIRECT", false).find("local (LN_)"), std::string::npos);
  EXPECT_NE(algorithm_problem("GN_MLSL", true).find("needs a local algorithm"), std::string::npos);
  EXPECT_NE(algorithm_problem("LD_MMA", false).find("derivative-free"), std::string::npos);
}

}  // namespace
}  // namespace gyrorig::design
