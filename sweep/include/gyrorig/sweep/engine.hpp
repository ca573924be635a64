#pragma once
// The sweep engine (after Drake's MonteCarloSimulation): cases enumerated deterministically,
// case k = design point k / seeds, seed index k % seeds; each case's seeds derive from (the
// sweep's seed, k) alone, or with common seeds from (the sweep's seed, its seed index) alone,
// one stream each for the physics, the sensors and the calibration;
// every case runs through pipeline::run_trial with a shared pipeline::PhysicsCache, so cases
// that share a rig design simulate the pendulum once. Cases run on oneTBB threads; results
// are stored by case index, so they never depend on the thread count or the finishing order.
// A case that fails (an input the pipeline refuses, a calibration that cannot converge) is a
// result with its status and reason, never an aborted sweep.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "gyrorig/batch/case_seeds.hpp"
#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/pipeline/trial.hpp"
#include "gyrorig/sweep/design.hpp"
#include "gyrorig/sweep/sweep_file.hpp"

namespace gyrorig::sweep {

struct CaseId {
  std::size_t index = 0, point = 0, seed = 0;  // seed: 0 ... seeds - 1
};

// What a case runs: the base scene with these overrides, and these calibration options.
struct CaseSetup {
  CaseId id;
  batch::CaseSeeds seeds;
  std::vector<std::string> scene_overrides;  // "key=value" of the point, then "seed=<sensors>"
  calib::CalibrationOptions calibration;     // defaults, the point's calibrate.* and the seed
};

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct CaseResult {
  CaseId id;
  core::TrialStatus status = core::TrialStatus::kNotRun;
  std::string reason;                                 // why, when not ok
  double omega_n_rad_s = kNoValue, zeta = kNoValue;   // the rig (the paper's linear model)
  double swing_s = kNoValue;                          // release to the stop of the swing
  double peak_rate_dps = kNoValue;                    // the largest |theta dot| of the truth
  std::vector<pipeline::ChannelComparison> channels;  // compare_with_truth's
};

class SweepPlan {
 public:
  explicit SweepPlan(SweepSpec spec);
  const SweepSpec& spec() const { return spec_; }
  const Design& design() const { return design_; }
  std::size_t cases() const { return design_.points.size() * spec_.seeds; }
  CaseId case_id(std::size_t index) const;
  // Throws std::out_of_range for an index >= cases(); core::InputError for a calibrate.*
  // value out of range (a sampled one).
  CaseSetup setup(std::size_t index) const;
  // The base scene with the case's overrides (load_scene: throws core::InputError).
  scene::Scene scene(const CaseSetup& setup) const;
  // The base scene with the point's scene keys, its seed the base's: what every case of the
  // point shares (a case runs it with its own sensor seed).
  scene::Scene point_scene(std::size_t point) const;

 private:
  SweepSpec spec_;
  Design design_;
};

// One case in memory, exactly as the sweep runs it; throws what the pipeline throws. Its scene
// is loaded with every override, the seed too (so the result's scene.yaml repeats it), or
// given: the point's scene (SweepPlan::point_scene), shared by the point's cases; the sensors
// draw from the case's seed either way.
pipeline::TrialResult run_case_trial(const SweepPlan& plan, std::size_t index,
                                     pipeline::PhysicsCache* cache = nullptr,
                                     const scene::Scene* point_scene = nullptr);
// A finished trial as a row.
CaseResult case_result(const CaseId& id, const pipeline::TrialResult& trial);
// One case as a row: a core::InputError is status "failed", any other exception "error".
CaseResult run_case(const SweepPlan& plan, std::size_t index,
                    pipeline::PhysicsCache* cache = nullptr,
                    const scene::Scene* point_scene = nullptr);

struct RunOptions {
  int threads = 0;  // 0: one per core
  // After each case, from the thread that ran it, one call at a time: the fraction of the
  // cases done and their count.
  std::function<void(double fraction, std::size_t done)> progress;
  const std::atomic<bool>* cancel = nullptr;  // set: cases not yet started are not run
  // Only these case indices (a shard, the cases a resumed run still needs); empty: every case.
  // The others stay "not_run".
  std::vector<std::size_t> only;
  // After each case, with the progress lock held: the finished case (a journal writes it).
  std::function<void(const CaseResult&)> on_case;
  // Rig designs whose physics stay cached (least recently used go first); 0: four per thread.
  std::size_t designs_kept = 0;
};

// The order cases are handed to the threads: blocks of `block` points (one per thread), each
// block's cases seed by seed, so that the threads start on different rig designs instead of
// waiting for one physics, and a block's points finish together. Position i of 0 ... points x
// seeds - 1 -> the case index (point x seeds + seed). The results do not depend on it.
std::size_t case_in_work_order(std::size_t i, std::size_t points, std::size_t seeds,
                               std::size_t block);

struct SweepRun {
  std::vector<CaseResult> cases;  // by case index
  std::size_t simulations = 0;    // physics runs (rig designs)
  bool cancelled = false;
};

SweepRun run_sweep(const SweepPlan& plan, const RunOptions& options = {});

}  // namespace gyrorig::sweep
