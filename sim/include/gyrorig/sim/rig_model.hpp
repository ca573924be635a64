#pragma once
#include <functional>
#include <memory>

#include "gyrorig/sim/rig_spec.hpp"
#include "gyrorig/sim/truth_trace.hpp"

namespace gyrorig::sim {

// Derived constants of the built model (Simbody's combined mass properties).
struct RigConstants {
  double mass_kg = 0.0;                 // swinging mass
  double com_distance_m = 0.0;          // centre of mass from the pivot axis
  double inertia_pivot_kg_m2 = 0.0;     // about the pivot axis
  double gravity_effective_m_s2 = 0.0;  // g component in the swing plane (level error)
  double omega_n_rad_s = 0.0;           // sqrt(m g d / I)
  double zeta = 0.0;                    // c / (2 omega_n I), viscous part only
  double damped_period_s = 0.0;         // 2 pi / (omega_n sqrt(1 - zeta^2))
  double rest_angle_deg = 0.0;          // equilibrium under the level error
};

// Called now and then during long work: fraction done in [0, 1].
using ProgressFn = std::function<void(double fraction)>;

// The Simbody model of the rig, built once from a RigSpec and immutable afterwards.
// simulate() is const and owns its own State, so several trials may run in parallel.
class RigModel {
 public:
  explicit RigModel(const RigSpec& spec);
  ~RigModel();
  RigModel(RigModel&&) noexcept;
  RigModel& operator=(RigModel&&) noexcept;

  const RigSpec& spec() const;
  const RigConstants& constants() const;

  // Integrates the trial and samples the truth at `trial.internal_rate_Hz`.
  TruthTrace simulate(const TrialSpec& trial, const ProgressFn& progress = {}) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Resamples a trace to another uniform rate (<= the trace's own) by the same interpolation
// the trace was built with, so truth.csv can be written at the logger's rate.
TruthTrace resample(const TruthTrace& trace, double rate_Hz);

}  // namespace gyrorig::sim
