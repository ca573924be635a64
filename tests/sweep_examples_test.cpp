// The example sweeps of scenes/sweeps/: each reads, and its first and last cases run (a
// reduced count: the whole sweeps take tens of seconds each).
#include <gtest/gtest.h>

#include <filesystem>

#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/sweep/results.hpp"
#include "sweep_fixtures.hpp"

namespace gyrorig::sweep {
namespace {

TEST(ExampleSweeps, EachReadsAndItsEndCasesRun) {
  const auto dir = std::filesystem::path(testing::paper_scene()).parent_path() / "sweeps";
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const SweepPlan plan(read_sweep_file(entry.path().string()));
    EXPECT_EQ(plan.spec().name, entry.path().stem().string());
    EXPECT_LE(plan.cases(), 100u) << entry.path();  // seconds on two cores
    pipeline::PhysicsCache cache;
    for (std::size_t k : {std::size_t{0}, plan.cases() - 1}) {
      const CaseResult c = run_case(plan, k, &cache);
      EXPECT_EQ(c.status, core::TrialStatus::kOk)
          << entry.path() << " case " << k << ": " << c.reason;
      ASSERT_FALSE(c.channels.empty());
      // Every example calibrates within a few per cent of the as-built truth.
      EXPECT_LT(std::abs(c.channels[0].method("least_squares")->relative_error_pct), 5.0)
          << entry.path() << " case " << k;
      // A sweep ranked against the encoder has its methods to rank by.
      if (plan.spec().objective.column.find(".encoder.") != std::string::npos) {
        ASSERT_NE(find_method(&c.channels[0], "encoder.least_squares"), nullptr) << entry.path();
      }
    }
  }
  EXPECT_EQ(files, 10u);
}

}  // namespace
}  // namespace gyrorig::sweep
