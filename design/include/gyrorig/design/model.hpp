#pragma once
// The prediction of a rig design without Monte Carlo: the design's recording (the sweep
// engine's case 0 of the design as a one-point sweep on the file's seed, its physics from a
// shared pipeline::PhysicsCache, so a rig design is simulated once however often the search
// comes back to it), calibrated, and Kc's uncertainty read from the calibration's GUM budget
// (calib/uncertainty_budget.hpp). The budget's reference_scale line is that recording's (the
// static table's fit covariance); every other line is from a second recording of the same
// design and seed with the protractor exact. The static table's error is one draw common to the
// whole swing, and in a single recording the lines that resample the swing's residuals (the
// bootstrap's wander, the cubic's Newey-West error) see its shape as swing noise and count it a
// second time: on the paper rig at 28 passes, zero rate, they add 0.046 % to a reference_scale
// line of 0.061 % where 100 seeds spread by 0.061 % (docs/design.md, "The prediction").
// The line's bend (the least-squares slope above the scale at zero rate: the scene's gyro cubic
// over the recorded swing) is a bias no interval carries: the expected rms error adds it to u_c
// in quadrature. The derived quantities a constraint may name come from the same trial: the
// truth's peak rate over the gyro's full scale, the swing, the time on the rig and the swinging
// mass.
#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gyrorig/calib/uncertainty_budget.hpp"
#include "gyrorig/design/design_file.hpp"
#include "gyrorig/pipeline/physics.hpp"
#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/sweep/sweep_file.hpp"

namespace gyrorig::design {

struct Evaluation {
  std::size_t index = 0;            // in the order evaluated
  std::string phase;                // global, local, profile, sensitivity, base
  std::vector<double> x;            // snapped (empty for the base scene as written)
  std::vector<std::string> values;  // each variable's --set text
  bool ok = false;                  // false: the design's trial failed (reason says why)
  std::string reason;
  std::array<double, kQuantities> q{};  // by Quantity
  double bias_pct = 0.0;                // the line's bend (0 at zero rate)
  calib::UncertaintyBudget budget;      // the recording's, for the report
  double objective = 0.0;               // the file's objective, time weight included
  bool feasible = false;
  double violation = 0.0;  // sum of each constraint's excess relative to its limit
  // Per constraint of the file: limit - value (max) or value - limit (min), the smaller of the
  // two when both; >= 0 where it holds.
  std::vector<double> margins;
  double quantity(Quantity w) const { return q[static_cast<std::size_t>(w)]; }
  // What the search minimises: the objective where feasible, above every feasible objective
  // by the violation where not, higher still where the trial failed.
  double penalised() const { return penalised(objective, 0.0); }
  // The same of `value` (another quantity of this design, for a front's scans) with
  // `extra_violation` (a scan's own bound, relative) counted as a constraint's.
  double penalised(double value, double extra_violation) const;
};

// The design's sweep keys: the file's set: keys, then every variable at its value (one-item
// lists), as a sweep's grid.
std::vector<sweep::SweptKey> design_keys(const DesignSpec& spec,
                                         const std::vector<std::string>& values);
// A sweep of the design: `seeds` cases on common seeds from the file's seed; no values: the
// base scene with the file's set: keys alone.
sweep::SweepSpec design_sweep(const DesignSpec& spec, const std::vector<std::string>& values,
                              std::size_t seeds);

// The budget of `design` with every line but reference_scale taken from `exact_table` (the
// same design's recording with the protractor exact), u_c and the dominant line recomputed.
calib::UncertaintyBudget merged_budget(const calib::UncertaintyBudget& design,
                                       const calib::UncertaintyBudget& exact_table);
// design_sweep of one seed with sensors.pot_static.angle_setting_std_deg at 0.
sweep::SweepSpec exact_table_sweep(const DesignSpec& spec, const std::vector<std::string>& values);

class Model {
 public:
  explicit Model(DesignSpec spec);
  const DesignSpec& spec() const { return spec_; }

  // The design at x (snapped first). An evaluation of values already seen is not run again:
  // its record is copied with this phase, so design.csv lists what the search asked for.
  const Evaluation& evaluate(const std::vector<double>& x, const std::string& phase);
  // The base scene as written (the configuration the design is compared with).
  const Evaluation& evaluate_base();

  const std::vector<Evaluation>& evaluations() const { return evaluations_; }
  std::size_t simulations() const { return cache_.simulations(); }
  std::size_t trials() const { return trials_; }

 private:
  struct Recorded {
    pipeline::TrialResult trial;                  // the design's recording, calibrated
    sweep::CaseResult row;                        // its peak rate and swing
    calib::UncertaintyBudget budget;              // the Kc's, as predicted
    bool zero_rate = false;                       // calibrate.zero_rate_scale
    double full_scale_dps = 0.0;                  // the gyro's datasheet range
    Eigen::Index swing_begin = 0, swing_end = 0;  // the line's swing, against its reference
  };
  Recorded record(const std::vector<std::string>& values) const;
  Evaluation predict(const std::vector<std::string>& values) const;
  void judge(Evaluation& e) const;
  DesignSpec spec_;
  mutable pipeline::PhysicsCache cache_;
  std::map<std::vector<std::string>, std::size_t> seen_;  // values -> first evaluation
  std::vector<Evaluation> evaluations_;
  mutable std::size_t trials_ = 0;
};

}  // namespace gyrorig::design
