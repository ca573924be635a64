#include "gyrorig/pipeline/trial.hpp"

#include <cmath>
#include <stdexcept>

#include "gyrorig/calib/method_scales.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::pipeline {

namespace {

MethodComparison compare(const std::string& method, const calib::Estimate& e, double truth) {
  MethodComparison m;
  m.method = method;
  m.scale_V_per_dps = e.value;
  m.error_V_per_dps = e.value - truth;
  m.relative_error_pct = 100.0 * m.error_V_per_dps / truth;
  m.ci95_lo_V_per_dps = e.ci95_lo;
  m.ci95_hi_V_per_dps = e.ci95_hi;
  m.covers = e.ci95_lo <= truth && truth <= e.ci95_hi;
  return m;
}

// The anharmonic self-calibration only when it was estimated: absent, it has no row (its
// columns stay empty) rather than an error of NaN that would count as a miss.
std::vector<MethodComparison> compare_methods(const calib::GyroCalibration& g, double truth) {
  std::vector<MethodComparison> out;
  for (const auto& [method, e] : calib::method_scales(g)) {
    if (e == &g.anharmonic && !std::isfinite(e->value)) continue;
    out.push_back(compare(method, *e, truth));
  }
  return out;
}

}  // namespace

const MethodComparison* ChannelComparison::method(const std::string& name) const {
  for (const auto& m : methods) {
    if (m.method == name) return &m;
  }
  return nullptr;
}

const ChannelComparison* TruthComparison::channel(const std::string& name) const {
  for (const auto& c : channels) {
    if (c.channel == name) return &c;
  }
  return nullptr;
}

TruthComparison compare_with_truth(const std::vector<io::GyroTruth>& truth,
                                   const calib::CalibrationResult& calibration) {
  TruthComparison out;
  for (std::size_t i = 0; i < calibration.gyros.size(); ++i) {
    const calib::GyroCalibration& g = calibration.gyros[i];
    const io::GyroTruth* t = nullptr;
    for (const auto& candidate : truth) {
      if (candidate.name == g.name) t = &candidate;
    }
    if (!t) throw std::logic_error("no truth for the calibrated channel " + g.name);
    ChannelComparison c;
    c.channel = g.name;
    // The scale the rig measures, about the chip's own axis as calibrate reports it.
    const double k = t->pivot_scale_V_per_dps * g.pivot_axis_sign;
    c.truth_scale_V_per_dps = k;
    c.truth_zero_bias_V = t->rest_zero_rate_V;
    c.methods = compare_methods(g, k);
    if (calibration.encoder) c.encoder_methods = compare_methods(calibration.encoder->gyros[i], k);
    if (i < calibration.combined.size() && calibration.combined[i].absent_reason.empty()) {
      c.all_references_methods = {
          compare("least_squares", calibration.combined[i].kc_V_per_dps, k)};
    }
    c.zero_bias_V = g.zero_bias_V.value;
    c.zero_bias_error_V = g.zero_bias_V.value - t->rest_zero_rate_V;
    c.verdict = g.verdict.verdict;
    c.polarity = g.verdict.polarity;
    out.channels.push_back(std::move(c));
  }
  return out;
}

TrialResult run_trial(const scene::Scene& scene, const TrialOptions& options) {
  TrialResult r;
  r.scene = scene;
  if (options.physics) {
    r.physics = options.physics;
  } else if (options.cache) {
    r.physics = options.cache->get(scene, options.progress);
  } else {
    r.physics = simulate_physics(scene, options.progress);
  }
  r.sensors = record_sensors(scene, r.physics->motion, options.sensor_seed.value_or(scene.seed),
                             r.physics->model ? &r.physics->model->imu_geometry() : nullptr);
  if (!options.frame_times_s.empty()) {
    r.frames = frames_at(scene, *r.physics, options.frame_times_s);
  }
  if (!options.calibrate) return r;
  if (scene.table) {
    throw core::InputError(scene.file +
                           ": rig.type: a rate table's trial is calibrated from its folder "
                           "(gyrorig simulate, then gyrorig calibrate DIR)");
  }
  r.inputs = calibration_inputs(lab_recording(scene, r.sensors), options.mapping);
  r.calibration = calib::calibrate(r.inputs->input, options.calibration);
  r.comparison = compare_with_truth(r.sensors.gyro_truth, *r.calibration);
  return r;
}

}  // namespace gyrorig::pipeline
