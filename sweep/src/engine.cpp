#include "gyrorig/sweep/engine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sweep/calibration_keys.hpp"

namespace gyrorig::sweep {

namespace {

CaseResult not_ok(const CaseId& id, core::TrialStatus status, const std::string& reason) {
  CaseResult r;
  r.id = id;
  r.status = status;
  r.reason = reason;
  return r;
}

}  // namespace

SweepPlan::SweepPlan(SweepSpec spec) : spec_(std::move(spec)), design_(make_design(spec_)) {}

CaseId SweepPlan::case_id(std::size_t index) const {
  if (index >= cases()) {
    throw std::out_of_range("case " + std::to_string(index) + " of a sweep of " +
                            std::to_string(cases()) + " cases (0 ... " +
                            std::to_string(cases() - 1) + ")");
  }
  return CaseId{index, index / spec_.seeds, index % spec_.seeds};
}

CaseSetup SweepPlan::setup(std::size_t index) const {
  CaseSetup c;
  c.id = case_id(index);
  // Common seeds: the case's streams from its seed index alone, the same on every point.
  c.seeds = batch::case_seeds(spec_.base_seed, spec_.common_seeds ? c.id.seed : index);
  const auto& values = design_.points[c.id.point];
  const std::string prefix = kCalibratePrefix;
  for (std::size_t k = 0; k < design_.keys.size(); ++k) {
    const std::string& key = design_.keys[k];
    if (key.rfind(prefix, 0) == 0) {
      set_calibration_option(c.calibration, key.substr(prefix.size()), values[k]);
    } else {
      c.scene_overrides.push_back(key + "=" + values[k]);
    }
  }
  c.scene_overrides.push_back("seed=" + std::to_string(c.seeds.sensors));
  c.calibration.seed = c.seeds.calibration;
  return c;
}

scene::Scene SweepPlan::scene(const CaseSetup& setup) const {
  return scene::load_scene(spec_.base, setup.scene_overrides);
}

scene::Scene SweepPlan::point_scene(std::size_t point) const {
  const CaseSetup first = setup(point * spec_.seeds);
  const std::vector<std::string> keys(first.scene_overrides.begin(),
                                      first.scene_overrides.end() - 1);  // all but the seed
  return scene::load_scene(spec_.base, keys);
}

pipeline::TrialResult run_case_trial(const SweepPlan& plan, std::size_t index,
                                     pipeline::PhysicsCache* cache,
                                     const scene::Scene* point_scene) {
  const CaseSetup setup = plan.setup(index);
  pipeline::TrialOptions o;
  o.calibration = setup.calibration;
  o.cache = cache;
  o.sensor_seed = setup.seeds.sensors;
  return pipeline::run_trial(point_scene ? *point_scene : plan.scene(setup), o);
}

CaseResult case_result(const CaseId& id, const pipeline::TrialResult& trial) {
  CaseResult r;
  r.id = id;
  r.status = core::TrialStatus::kOk;
  const auto& p = *trial.physics;
  r.omega_n_rad_s = p.constants.omega_n_rad_s;
  r.zeta = p.constants.zeta;
  r.swing_s = p.trace.stop_t_s - p.trace.release_t_s;
  double peak = 0.0;
  for (double w : p.trace.omega_rad_s) peak = std::max(peak, std::abs(w));
  r.peak_rate_dps = peak * core::kDegPerRad;
  if (trial.comparison) r.channels = trial.comparison->channels;
  return r;
}

CaseResult run_case(const SweepPlan& plan, std::size_t index, pipeline::PhysicsCache* cache,
                    const scene::Scene* point_scene) {
  const CaseId id = plan.case_id(index);
  try {
    return case_result(id, run_case_trial(plan, index, cache, point_scene));
  } catch (const core::InputError& e) {
    return not_ok(id, core::TrialStatus::kFailed, e.what());
  } catch (const std::exception& e) {
    return not_ok(id, core::TrialStatus::kError, e.what());
  }
}

}  // namespace gyrorig::sweep
