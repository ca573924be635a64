#pragma once
#include <functional>
#include <memory>

#include "gyrorig/sim/rig_constants.hpp"
#include "gyrorig/sim/rig_spec.hpp"
#include "gyrorig/sim/truth_trace.hpp"

namespace gyrorig::sim {

// Called now and then during long work: fraction done in [0, 1].
using ProgressFn = std::function<void(double fraction)>;

// The Simbody model of the rig, built once from a RigSpec and immutable afterwards.
// simulate() is const and owns its own State, so several trials may run in parallel.
class RigModel {
 public:
  // `stopper_deg` only places the stopper's decoration (the trial's release angle: pass
  // trial.release_deg); the dynamics do not depend on it. Throws std::invalid_argument on a
  // spec the physics cannot build (scenes/ rejects such values with file and line first).
  explicit RigModel(const RigSpec& spec, double stopper_deg = TrialSpec{}.release_deg);
  ~RigModel();
  RigModel(RigModel&&) noexcept;
  RigModel& operator=(RigModel&&) noexcept;

  const RigSpec& spec() const;
  const RigConstants& constants() const;
  // The IMU board's placement on the arm and the gravity it sits in (the trace carries it).
  const ImuGeometry& imu_geometry() const;

  // Integrates the trial and samples the truth at `trial.internal_rate_Hz` (docs/physics.md:
  // rest period, release, stop rule, interpolation). Thread-safe: each call owns its State.
  // Throws std::invalid_argument on a trial out of range.
  TruthTrace simulate(const TrialSpec& trial, const ProgressFn& progress = {}) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Resamples a trace to another uniform rate (<= the trace's own) by the same interpolation
// the trace was built with, so truth.csv can be written at the logger's rate. Samples that
// fall on the trace's own times are copied exactly (2000 -> 200 Hz takes every 10th); others
// are quintic Hermite interpolated in theta, with the IMU columns recomputed exactly from the
// interpolated motion. Throws std::invalid_argument if rate_Hz is not in (0, trace.rate_Hz],
// or, for a rate table's trace (imu_on_pendulum false), if a sample falls between its own.
TruthTrace resample(const TruthTrace& trace, double rate_Hz);

}  // namespace gyrorig::sim
