#include "gyrorig/design/model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/core/interrupt.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sweep/engine.hpp"

namespace gyrorig::design {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Above any Kc uncertainty in % a feasible design can have, so an infeasible one always ranks
// below every feasible one; a failed trial ranks below both.
constexpr double kInfeasible = 1.0e6;
constexpr double kFailed = 1.0e9;
constexpr const char* kReferenceScale = "reference_scale";
constexpr const char* kProtractorKey = "sensors.pot_static.angle_setting_std_deg";

const calib::GyroCalibration* gyro_of(const pipeline::TrialResult& t, const std::string& name) {
  if (!t.calibration) return nullptr;
  for (const auto& g : t.calibration->gyros)
    if (g.name == name) return &g;
  return nullptr;
}

// The static holds (every trial of every angle, the accelerometer's six faces when it is
// recorded), the rest before the release and the swing: what the recording spans.
double time_on_rig_s(const scene::Scene& s, double swing_s) {
  const auto& ps = s.sensors.pot_static;
  const double holds = static_cast<double>(sensors::pot_static_angles_deg(ps).size()) *
                       static_cast<double>(ps.trials) * ps.hold_s;
  const double faces = ps.accelerometer ? 6.0 * ps.accelerometer->six_position_hold_s : 0.0;
  return holds + faces + s.trial.rest_s + swing_s + s.trial.post_stop_s;
}

// The least-squares line's bend, % of Kc: the as-built cubic k (the scene's gyro axis of the
// channel) times the regression slope of omega^3 on omega over the swing the line was fitted
// to, [begin, end) (calib/zero_rate_scale.hpp). From the physics, not from the recording's own
// cubic fit, whose c the pot's static error moves as much as the bend itself (0.21 % on the
// paper rig's seed 1 against a mean line error of 0.11 % over 100 seeds). The rate is the pot's
// filtered one: against the encoder, over the encoder's swing (the same samples, and a rate
// noise far below the swing's hundreds of deg/s).
double line_bend_pct(const pipeline::TrialResult& t, const std::string& channel, Eigen::Index begin,
                     Eigen::Index end) {
  const sensors::GyroAxisSpec* axis = nullptr;
  for (const auto& g : t.sensors.gyro_truth) {
    if (g.name == channel)
      axis = &t.scene.sensors.board.gyro.axes.at(static_cast<std::size_t>(g.index));
  }
  if (!axis) return kNaN;
  const Eigen::VectorXd w = t.calibration->omega_dps.segment(begin, end - begin);
  const Eigen::ArrayXd d = w.array() - w.mean();
  const Eigen::ArrayXd w3 = w.array().cube();
  const double beta_dps2 = (d * (w3 - w3.mean())).sum() / d.square().sum();
  return 100.0 * sensors::cubic_coefficient_per_dps2(*axis) * beta_dps2;
}

// The pot's swing beyond the static table's angles, deg (0 inside it or without a table).
double beyond_table_deg(const calib::CalibrationResult& c) {
  const auto b = calib::swing_beyond_table(c, 0.0);
  if (!b) return 0.0;
  return std::max({0.0, b->table_min_deg - b->swing_min_deg, b->swing_max_deg - b->table_max_deg});
}

const calib::GyroCalibration* encoder_gyro_of(const pipeline::TrialResult& t,
                                              const std::string& name) {
  if (!t.calibration || !t.calibration->encoder) return nullptr;
  for (const auto& g : t.calibration->encoder->gyros)
    if (g.name == name) return &g;
  return nullptr;
}

}  // namespace

calib::UncertaintyBudget merged_budget(const calib::UncertaintyBudget& design,
                                       const calib::UncertaintyBudget& exact_table) {
  calib::UncertaintyBudget b = exact_table;
  b.kc_V_per_dps = design.kc_V_per_dps;
  double sum2 = 0.0, largest = -1.0;
  for (auto& line : b.lines) {
    if (line.source == kReferenceScale) {
      for (const auto& d : design.lines)
        if (d.source == kReferenceScale) line = d;
    }
    sum2 += line.contribution_V_per_dps * line.contribution_V_per_dps;
    if (line.contribution_V_per_dps > largest) {
      largest = line.contribution_V_per_dps;
      b.dominant = line.source;
    }
  }
  b.combined_V_per_dps = std::sqrt(sum2);
  b.expanded_V_per_dps = b.coverage_factor * b.combined_V_per_dps;
  return b;
}

sweep::SweepSpec exact_table_sweep(const DesignSpec& spec, const std::vector<std::string>& values) {
  std::vector<sweep::SweptKey> keys = design_keys(spec, values);
  bool replaced = false;
  for (auto& k : keys) {
    if (k.key == kProtractorKey) k.values.values = {"0"}, replaced = true;
  }
  if (!replaced) {
    sweep::SweptKey k;
    k.key = kProtractorKey;
    k.values.values = {"0"};
    keys.push_back(std::move(k));
  }
  sweep::SweepSpec s = sweep::point_sweep(spec.file, spec.name, spec.base, std::move(keys), 1);
  s.base_seed = spec.seed;
  s.common_seeds = true;
  return s;
}

double Evaluation::penalised(double value, double extra_violation) const {
  if (!ok) return kFailed;
  if (feasible && !(extra_violation > 0.0)) return value;
  return kInfeasible * (1.0 + violation + extra_violation);
}

std::vector<sweep::SweptKey> design_keys(const DesignSpec& spec,
                                         const std::vector<std::string>& values) {
  std::vector<sweep::SweptKey> keys;
  const auto add = [&keys](const std::string& key, int line, const std::string& value) {
    sweep::SweptKey k;
    k.key = key;
    k.line = line;
    k.values.kind = sweep::DistributionKind::kList;
    k.values.values = {value};
    keys.push_back(std::move(k));
  };
  for (const auto& f : spec.fixed) add(f.key, f.line, f.value);
  for (std::size_t i = 0; i < values.size(); ++i) {
    add(spec.variables[i].key, spec.variables[i].line, values[i]);
  }
  return keys;
}

sweep::SweepSpec design_sweep(const DesignSpec& spec, const std::vector<std::string>& values,
                              std::size_t seeds) {
  sweep::SweepSpec s =
      sweep::point_sweep(spec.file, spec.name, spec.base, design_keys(spec, values), seeds);
  s.base_seed = spec.seed;
  s.common_seeds = true;
  return s;
}

Model::Model(DesignSpec spec) : spec_(std::move(spec)), cache_(8) {}

// Against the pot: the design's recording and its twin with the protractor exact (the budget's
// swing lines from the twin, model.hpp). Against the encoder, whose scale is exact and has no
// static table to count twice: the encoder block's budget of the one recording.
Model::Recorded Model::record(const std::vector<std::string>& values) const {
  const sweep::SweepPlan plan(design_sweep(spec_, values, 1));
  Recorded r;
  r.trial = sweep::run_case_trial(plan, 0, &cache_);
  r.row = sweep::case_result(plan.case_id(0), r.trial);
  r.zero_rate = plan.setup(0).calibration.zero_rate_scale;
  ++trials_;
  const calib::GyroCalibration* g = gyro_of(r.trial, spec_.channel);
  if (!g) throw core::InputError("the calibration has no channel " + spec_.channel);
  r.full_scale_dps = g->datasheet.full_scale_dps;
  if (spec_.encoder_reference) {
    const calib::GyroCalibration* ge = encoder_gyro_of(r.trial, spec_.channel);
    if (!ge) throw core::InputError("no calibration against the encoder of " + spec_.channel);
    r.budget = ge->uncertainty_budget;
    r.swing_begin = r.trial.calibration->encoder->swing_begin;
    r.swing_end = r.trial.calibration->encoder->swing_end;
    return r;
  }
  const sweep::SweepPlan exact(exact_table_sweep(spec_, values));
  const pipeline::TrialResult tx = sweep::run_case_trial(exact, 0, &cache_);
  ++trials_;
  const calib::GyroCalibration* gx = gyro_of(tx, spec_.channel);
  if (!gx) throw core::InputError("the calibration has no channel " + spec_.channel);
  r.budget = merged_budget(g->uncertainty_budget, gx->uncertainty_budget);
  r.swing_begin = r.trial.calibration->swing_begin;
  r.swing_end = r.trial.calibration->swing_end;
  return r;
}

Evaluation Model::predict(const std::vector<std::string>& values) const {
  Evaluation e;
  e.values = values;
  e.q.fill(kNaN);
  try {
    const Recorded r = record(values);
    const pipeline::TrialResult& t = r.trial;
    const sweep::CaseResult& row = r.row;
    e.budget = r.budget;
    const double u_pct = 100.0 * e.budget.combined_V_per_dps / std::abs(e.budget.kc_V_per_dps);
    e.bias_pct = r.zero_rate ? 0.0 : line_bend_pct(t, spec_.channel, r.swing_begin, r.swing_end);
    const auto set = [&e](Quantity q, double v) { e.q[static_cast<std::size_t>(q)] = v; };
    set(Quantity::kCombinedUncertaintyPct, u_pct);
    set(Quantity::kExpectedRmsErrorPct, std::hypot(u_pct, e.bias_pct));
    set(Quantity::kPeakRateFraction, row.peak_rate_dps / r.full_scale_dps);
    set(Quantity::kSwingS, row.swing_s);
    set(Quantity::kTimeOnRigS, time_on_rig_s(t.scene, row.swing_s));
    set(Quantity::kArmMassKg, t.physics->constants.mass_kg);
    set(Quantity::kSwingBeyondTableDeg, beyond_table_deg(*t.calibration));
    e.ok = true;
  } catch (const core::Interrupted&) {
    throw;
  } catch (const std::exception& ex) {
    // A design the pipeline refuses or cannot calibrate is a failed point of the search.
    e.reason = ex.what();
  }
  return e;
}

void Model::judge(Evaluation& e) const {
  e.margins.clear();
  e.violation = 0.0;
  e.feasible = e.ok;
  for (const auto& c : spec_.constraints) {
    const double v = e.quantity(c.quantity);
    double margin = std::numeric_limits<double>::infinity();
    if (c.max) margin = std::min(margin, *c.max - v);
    if (c.min) margin = std::min(margin, v - *c.min);
    if (!std::isfinite(v)) margin = kNaN;
    e.margins.push_back(margin);
    if (!(margin >= 0.0)) {
      e.feasible = false;
      const double limit = c.max && (!c.min || *c.max - v < v - *c.min) ? *c.max : *c.min;
      const double scale = limit != 0.0 ? std::abs(limit) : 1.0;
      e.violation += std::isfinite(margin) ? -margin / scale : 1.0;
    }
  }
  if (!e.ok) return;
  e.objective = e.quantity(spec_.objective.quantity) +
                spec_.objective.time_weight_pct_per_s * e.quantity(Quantity::kTimeOnRigS);
}

const Evaluation& Model::evaluate(const std::vector<double>& x, const std::string& phase) {
  core::throw_if_interrupted();
  std::vector<double> snapped(x.size());
  std::vector<std::string> values(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    snapped[i] = spec_.variables[i].snap(x[i]);
    values[i] = spec_.variables[i].text_of(snapped[i]);
  }
  Evaluation e;
  if (const auto it = seen_.find(values); it != seen_.end()) {
    e = evaluations_[it->second];
  } else {
    e = predict(values);
    judge(e);
    seen_.emplace(values, evaluations_.size());
  }
  e.x = snapped;
  e.phase = phase;
  e.index = evaluations_.size();
  evaluations_.push_back(std::move(e));
  return evaluations_.back();
}

const Evaluation& Model::evaluate_base() {
  Evaluation e = predict({});
  judge(e);
  e.phase = "base";
  e.index = evaluations_.size();
  evaluations_.push_back(std::move(e));
  return evaluations_.back();
}

}  // namespace gyrorig::design
