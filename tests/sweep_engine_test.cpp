// The engine (sweep/src/engine.cpp, run_sweep.cpp): a sweep's cases equal the same trials run
// alone on the overridden scene, the thread count changes no byte, the physics of a
// sensor-only sweep runs once, a case the pipeline refuses is a row, and cancel stops it.
#include "gyrorig/sweep/engine.hpp"

#include <gtest/gtest.h>

#include <set>

#include "gyrorig/core/random.hpp"
#include "gyrorig/sweep/results.hpp"
#include "sweep_fixtures.hpp"

namespace gyrorig::sweep {
namespace {

using testing::TempDir;
using testing::write_sweep;

SweepPlan small_plan(const TempDir& dir) {
  return SweepPlan(read_sweep_file(write_sweep(dir, testing::kSmallSweep)));
}

// The sweep on 1 and on 2 threads: results.csv and summary.csv the same bytes. The first run.
SweepRun same_bytes_on_one_and_two_threads(const SweepPlan& plan) {
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  SweepRun a = run_sweep(plan, one);
  const SweepRun b = run_sweep(plan, two);
  EXPECT_EQ(results_csv(plan, a.cases), results_csv(plan, b.cases));
  EXPECT_EQ(summary_csv(plan, summarize(plan, a.cases)),
            summary_csv(plan, summarize(plan, b.cases)));
  return a;
}

TEST(Engine, CasesAreTheTrialsRunAlone) {
  TempDir dir("sweep_engine");
  const SweepPlan plan = small_plan(dir);
  ASSERT_EQ(plan.cases(), 4u);
  RunOptions o;
  o.threads = 2;
  const SweepRun run = run_sweep(plan, o);
  EXPECT_EQ(run.simulations, 1u);  // only the sensors differ: one physics
  const char* const noise[] = {"0.01", "0.03"};
  for (std::size_t k = 0; k < 4; ++k) {
    const CaseResult& c = run.cases[k];
    ASSERT_EQ(c.status, core::TrialStatus::kOk) << c.reason;
    EXPECT_EQ(c.id.point, k / 2);
    EXPECT_EQ(c.id.seed, k % 2);
    // The same trial by hand: the base scene with the point's keys and the case's seed.
    const batch::CaseSeeds seeds = batch::case_seeds(1, k);
    const scene::Scene s = scene::load_scene(
        testing::paper_scene(),
        {"trial.max_duration_s=20",
         std::string("sensors.board.gyro.axes.y.noise_density_dps_per_rtHz=") + noise[k / 2],
         "seed=" + std::to_string(seeds.sensors)});
    pipeline::TrialOptions t;
    t.calibration.bootstrap_replicates = 50;
    t.calibration.seed = seeds.calibration;
    const pipeline::TrialResult alone = pipeline::run_trial(s, t);
    const auto& a = alone.comparison->channels.at(0);
    ASSERT_EQ(c.channels.size(), 1u);
    for (const auto& m : calibration_methods()) {
      EXPECT_EQ(c.channels[0].method(m)->scale_V_per_dps, a.method(m)->scale_V_per_dps) << m;
      EXPECT_EQ(c.channels[0].method(m)->ci95_hi_V_per_dps, a.method(m)->ci95_hi_V_per_dps) << m;
    }
    EXPECT_EQ(c.channels[0].zero_bias_error_V, a.zero_bias_error_V);
    EXPECT_EQ(c.zeta, alone.physics->second_order().zeta);
    // And the one-case API gives the same row.
    EXPECT_EQ(case_metrics(run_case(plan, k), plan.spec().channels),
              case_metrics(c, plan.spec().channels));
  }
  // Seeds redraw the noise: two seeds of one point differ.
  EXPECT_NE(run.cases[0].channels[0].method("least_squares")->scale_V_per_dps,
            run.cases[1].channels[0].method("least_squares")->scale_V_per_dps);
}

TEST(Engine, CommonSeedsDrawSeedJAlikeOnEveryPointAndReplayAlone) {
  TempDir dir("sweep_engine");
  std::string body = testing::kSmallSweep;
  body.replace(body.find("seeds: 2"), 8, "seeds: {count: 2, common: true}");
  const SweepPlan plan(read_sweep_file(write_sweep(dir, body)));
  const SweepPlan apart = small_plan(dir);
  for (std::size_t k = 0; k < plan.cases(); ++k) {
    // Case k = (point k / 2, seed k % 2) draws from (the sweep's seed 1, k % 2), not from k.
    const batch::CaseSeeds want = batch::case_seeds(1, k % 2);
    const CaseSetup c = plan.setup(k);
    EXPECT_EQ(c.seeds.sensors, want.sensors) << k;
    EXPECT_EQ(c.seeds.calibration, want.calibration) << k;
    EXPECT_EQ(c.calibration.seed, want.calibration) << k;
    EXPECT_EQ(c.scene_overrides.back(), "seed=" + std::to_string(want.sensors)) << k;
    EXPECT_EQ(apart.setup(k).seeds.sensors, batch::case_seeds(1, k).sensors) << k;  // default
  }
  const SweepRun a = same_bytes_on_one_and_two_threads(plan);
  for (std::size_t k = 0; k < plan.cases(); ++k) {
    EXPECT_EQ(case_metrics(run_case(plan, k), plan.spec().channels),
              case_metrics(a.cases[k], plan.spec().channels))
        << k;
  }
  // The two seeds of a point still differ.
  EXPECT_NE(a.cases[0].channels[0].method("least_squares")->scale_V_per_dps,
            a.cases[1].channels[0].method("least_squares")->scale_V_per_dps);
}

TEST(Engine, ThreadCountChangesNoByte) {
  TempDir dir("sweep_engine");
  same_bytes_on_one_and_two_threads(small_plan(dir));
}

TEST(Engine, ARefusedCaseIsARowWithItsReason) {
  TempDir dir("sweep_engine");
  // Stratum 0 of 6 of a normal(0.2, 0.4) lies below 0.2 - 0.967 * 0.4 < 0: at least one
  // negative mass, which the scene refuses.
  const SweepPlan plan(read_sweep_file(write_sweep(dir,
                                                   "grid:\n"
                                                   "  trial.max_duration_s: [20]\n"
                                                   "  calibrate.bootstrap_replicates: [20]\n"
                                                   "sample:\n"
                                                   "  count: 6\n"
                                                   "  params:\n"
                                                   "    rig.bob.mass_kg: {normal: [0.2, 0.4]}\n")));
  const SweepRun run = run_sweep(plan);
  std::size_t failed = 0;
  for (const auto& c : run.cases) {
    const double mass = std::stod(plan.design().points[c.id.point].back());
    if (mass <= 0.0) {
      ++failed;
      EXPECT_EQ(c.status, core::TrialStatus::kFailed);
      EXPECT_NE(c.reason.find("rig.bob.mass_kg"), std::string::npos) << c.reason;
      EXPECT_TRUE(std::isnan(c.zeta));
    } else {
      EXPECT_EQ(c.status, core::TrialStatus::kOk) << mass << ": " << c.reason;
    }
  }
  EXPECT_GE(failed, 1u);
  EXPECT_LT(failed, run.cases.size());
  const std::string csv = results_csv(plan, run.cases);
  EXPECT_NE(csv.find(",failed,"), std::string::npos);
}

TEST(Engine, CancelLeavesTheRestNotRun) {
  TempDir dir("sweep_engine");
  const SweepPlan plan = small_plan(dir);
  std::atomic<bool> cancel{false};
  RunOptions o;
  o.threads = 1;
  o.cancel = &cancel;
  std::vector<std::size_t> calls;
  o.progress = [&](double fraction, std::size_t done) {
    calls.push_back(done);
    EXPECT_DOUBLE_EQ(fraction, static_cast<double>(done) / 4.0);
    cancel = true;
  };
  const SweepRun run = run_sweep(plan, o);
  EXPECT_TRUE(run.cancelled);
  EXPECT_EQ(calls, std::vector<std::size_t>{1});
  EXPECT_EQ(run.cases[0].status, core::TrialStatus::kOk);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_EQ(run.cases[k].status, core::TrialStatus::kNotRun);
}

TEST(Engine, WorkOrderIsAPermutationStartingOnDifferentPoints) {
  for (std::size_t points : {1, 5, 7}) {
    for (std::size_t seeds : {1, 3}) {
      for (std::size_t block : {1, 2, 4}) {
        std::set<std::size_t> seen;
        for (std::size_t i = 0; i < points * seeds; ++i) {
          seen.insert(case_in_work_order(i, points, seeds, block));
        }
        EXPECT_EQ(seen.size(), points * seeds);
        EXPECT_EQ(*seen.rbegin(), points * seeds - 1);
      }
    }
  }
  // Two threads, 5 points x 3 seeds: points 0 and 1 first, then their second seeds.
  EXPECT_EQ(case_in_work_order(0, 5, 3, 2), 0u);
  EXPECT_EQ(case_in_work_order(1, 5, 3, 2), 3u);
  EXPECT_EQ(case_in_work_order(2, 5, 3, 2), 1u);
  EXPECT_EQ(case_in_work_order(12, 5, 3, 2), 12u);  // the last block holds point 4 alone
  EXPECT_EQ(case_in_work_order(14, 5, 3, 2), 14u);
}

TEST(Engine, CaseIndexOutOfRangeIsRefused) {
  TempDir dir("sweep_engine");
  const SweepPlan plan = small_plan(dir);
  EXPECT_THROW(plan.setup(4), std::out_of_range);
  const CaseSetup s = plan.setup(3);
  EXPECT_EQ(s.calibration.bootstrap_replicates, 50);
  EXPECT_EQ(s.scene_overrides.back(), "seed=" + std::to_string(batch::case_seeds(1, 3).sensors));
}

}  // namespace
}  // namespace gyrorig::sweep
