// Two objectives: which evaluations are non-dominated, the front in its order, the designs
// spread along it, and the epsilon-constraint scan of a real trade-off (more static passes: a
// smaller Kc uncertainty for more time on the rig).
#include "gyrorig/design/pareto.hpp"

#include <gtest/gtest.h>

#include "design_fixtures.hpp"
#include "gyrorig/design/advisor.hpp"

namespace gyrorig::design {
namespace {

constexpr Quantity kA = Quantity::kCombinedUncertaintyPct, kB = Quantity::kTimeOnRigS;

Evaluation made(std::size_t index, double a, double b, const std::string& value,
                bool feasible = true, const std::string& phase = "scan0.global") {
  Evaluation e;
  e.index = index;
  e.phase = phase;
  e.ok = true;
  e.feasible = feasible;
  e.values = {value};
  e.q.fill(0.0);
  e.q[static_cast<std::size_t>(kA)] = a;
  e.q[static_cast<std::size_t>(kB)] = b;
  return e;
}

TEST(DesignPareto, NonDominatedLeavesOutTheDominatedTheInfeasibleAndTheBase) {
  const std::vector<Evaluation> all = {
      made(0, 1.0, 10.0, "a"),                       // on the front
      made(1, 2.0, 5.0, "b"),                        // on the front
      made(2, 2.0, 6.0, "c"),                        // dominated by b
      made(3, 0.5, 1.0, "d", false),                 // would dominate all, but infeasible
      made(4, 0.1, 0.1, "f", true, "base"),          // the base scene: the comparison
      made(5, 1.0, 10.0, "a", true, "scan1.local"),  // a again: equal, not dominated
      made(6, 3.0, 5.0, "g"),                        // dominated by b (equal b, higher a)
      made(7, 0.9, 20.0, "e", true, "profile"),      // a profile's design counts too
  };
  const std::vector<bool> on = non_dominated(all, kA, kB);
  EXPECT_EQ(on, (std::vector<bool>{true, true, false, false, false, true, false, true}));
  // Each design once, the lowest first objective first.
  EXPECT_EQ(pareto_front(all, kA, kB), (std::vector<std::size_t>{7, 0, 1}));
}

TEST(DesignPareto, TheFrontIsSortedAndTiesGoByTheSecond) {
  const std::vector<Evaluation> all = {made(0, 3.0, 1.0, "c"), made(1, 1.0, 3.0, "a"),
                                       made(2, 2.0, 2.0, "b")};
  EXPECT_EQ(pareto_front(all, kA, kB), (std::vector<std::size_t>{1, 2, 0}));
}

TEST(DesignPareto, AlongTheFrontTakesBothEndsAndEvenSteps) {
  const std::vector<std::size_t> front = {10, 11, 12, 13, 14, 15, 16};
  EXPECT_EQ(along_front(front, 3), (std::vector<std::size_t>{10, 13, 16}));
  EXPECT_EQ(along_front(front, 1), (std::vector<std::size_t>{10}));
  EXPECT_EQ(along_front(front, 20), front);
  EXPECT_TRUE(along_front({}, 3).empty());
}

TEST(DesignPareto, TheScanFindsEveryPassCountOnTheFront) {
  const DesignResult r = run_design(testing::read_test_design(testing::quick_front_design(4)));
  // The first alone, the second alone, then three bounds from the second's least upwards.
  ASSERT_EQ(r.scans.size(), 5u);
  EXPECT_FALSE(r.scans[0].bound.has_value());
  EXPECT_EQ(r.scans[1].minimised, kB);
  EXPECT_EQ(r.evaluations[r.scans[1].best].values, std::vector<std::string>{"3"});
  EXPECT_EQ(r.evaluations[r.scans[0].best].values, std::vector<std::string>{"12"});
  for (std::size_t k = 3; k < r.scans.size(); ++k)
    EXPECT_GT(*r.scans[k].bound, *r.scans[k - 1].bound);
  // Both ends are the scans' anchors; each pass count is a trade-off, so the front holds every
  // one the scans reached, the time rising as the uncertainty falls.
  ASSERT_GE(r.front.size(), 4u);
  EXPECT_EQ(r.evaluations[r.front.front()].values, r.evaluations[r.scans[0].best].values);
  EXPECT_EQ(r.evaluations[r.front.back()].values, std::vector<std::string>{"3"});
  for (std::size_t k = 1; k < r.front.size(); ++k) {
    EXPECT_GT(r.evaluations[r.front[k]].quantity(kA), r.evaluations[r.front[k - 1]].quantity(kA));
    EXPECT_LT(r.evaluations[r.front[k]].quantity(kB), r.evaluations[r.front[k - 1]].quantity(kB));
  }
  EXPECT_EQ(r.optimum, r.front.front());
  ASSERT_EQ(r.confirmed.size(), 2u);  // confirm: top 2, the front's two ends
  EXPECT_EQ(r.confirmed.back().evaluation, r.front.back());
}

}  // namespace
}  // namespace gyrorig::design
