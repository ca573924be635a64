#pragma once
// The physics of one rig design, run once and shared: the built Simbody model, the truth
// trace at the internal rate, the rig's constants and how the paper's linear model compares.
// Immutable once made, so any number of trials (other seeds, other sensors) read it from any
// thread. The cache keys it by the resolved rig: and trial: of the scene.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "gyrorig/io/truth_files.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/motion_truth.hpp"
#include "gyrorig/sim/rig_model.hpp"
#include "gyrorig/sim/truth_trace.hpp"

namespace gyrorig::pipeline {

struct Physics {
  // The pendulum's model; none on the rate table (scene.table), whose constants and
  // second-order comparison stay zero.
  std::shared_ptr<const sim::RigModel> model;
  sim::TruthTrace trace;  // at trial.internal_rate_Hz
  sim::RigConstants constants;
  double release_deg = 0.0;     // the trial's, where the linear model starts
  sensors::MotionTruth motion;  // the trace as sensors/ takes it

  // How the paper's linear model compares with the run (truth.json "second_order_model"),
  // made at the first call and kept; any thread may call. The model at every sample of the
  // trace costs a few ms that a sweep, which reads only the constants, need not pay.
  const io::SecondOrderComparison& second_order() const;

 private:
  mutable std::once_flag second_order_once_;
  mutable io::SecondOrderComparison second_order_;
};

using ProgressFn = std::function<void(double)>;

// Builds the model and integrates the trial. Throws what sim/ throws for a spec it refuses.
std::shared_ptr<const Physics> simulate_physics(const scene::Scene& scene,
                                                const ProgressFn& progress = {});

// The paper's linear model against the nonlinear run (truth.json "second_order_model").
io::SecondOrderComparison compare_second_order(const sim::RigConstants& c,
                                               const sim::TruthTrace& trace, double release_deg);

// Copies the physics truth into what sensors/ takes.
sensors::MotionTruth to_motion_truth(const sim::TruthTrace& trace);

// Thread-safe: concurrent requests for one design wait for a single simulation. Entries are
// kept until the cache goes, or, with max_designs > 0, the least recently asked for goes when
// a new design would make more (a design's physics is tens of MB: a sweep over thousands of
// rig designs keeps the few it is running, and one asked for again after it went is simulated
// again, to the same bytes). A trial holds its own reference: evicting never pulls physics
// from under it. A scene must come from scene::load_scene (its physics_key); get() throws
// std::invalid_argument otherwise.
class PhysicsCache {
 public:
  explicit PhysicsCache(std::size_t max_designs = 0) : max_designs_(max_designs) {}
  std::shared_ptr<const Physics> get(const scene::Scene& scene, const ProgressFn& progress = {});
  std::size_t size() const;
  std::size_t simulations() const;  // how many get() calls had to simulate

 private:
  struct Entry {
    std::once_flag once;
    std::shared_ptr<const Physics> physics;
    std::uint64_t last_use = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Entry>> entries_;
  std::size_t simulations_ = 0;
  std::size_t max_designs_ = 0;
  std::uint64_t uses_ = 0;
};

}  // namespace gyrorig::pipeline
