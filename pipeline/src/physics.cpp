#include "gyrorig/pipeline/physics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sim/rate_table.hpp"
#include "gyrorig/sim/second_order_model.hpp"

namespace gyrorig::pipeline {

using core::kDegPerRad;

io::SecondOrderComparison compare_second_order(const sim::RigConstants& c,
                                               const sim::TruthTrace& trace, double release_deg) {
  const auto model = sim::second_order_model(c, release_deg / kDegPerRad);
  const double first_s = 10.0 * c.damped_period_s;
  double max_first = 0.0, sq_first = 0.0, max_all = 0.0;
  std::size_t n_first = 0;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const double t = trace.t_s[k] - trace.release_t_s;
    if (t < 0.0) continue;
    const double err_deg = std::abs(trace.theta_rad[k] - model.theta_rad(t)) * kDegPerRad;
    max_all = std::max(max_all, err_deg);
    if (t <= first_s) {
      max_first = std::max(max_first, err_deg);
      sq_first += err_deg * err_deg;
      ++n_first;
    }
  }
  io::SecondOrderComparison s;
  s.omega_n_rad_s = model.omega_n_rad_s();
  s.zeta = model.zeta();
  s.damped_period_s = model.damped_period_s();
  s.compared_first_s = first_s;
  s.theta_rms_error_first_deg = n_first ? std::sqrt(sq_first / double(n_first)) : 0.0;
  s.theta_max_error_first_deg = max_first;
  s.theta_max_error_deg = max_all;
  return s;
}

sensors::MotionTruth to_motion_truth(const sim::TruthTrace& trace) {
  const auto n = static_cast<Eigen::Index>(trace.size());
  sensors::MotionTruth m;
  m.rate_Hz = trace.rate_Hz;
  m.release_t_s = trace.release_t_s;
  m.t_s = Eigen::Map<const Eigen::VectorXd>(trace.t_s.data(), n);
  m.theta_rad = Eigen::Map<const Eigen::VectorXd>(trace.theta_rad.data(), n);
  m.w_I_rad_s.resize(n, 3);
  m.f_I_m_s2.resize(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto row = static_cast<std::size_t>(k);
    for (int i = 0; i < 3; ++i) {
      m.w_I_rad_s(k, i) = trace.imu_w_I_rad_s[row][static_cast<std::size_t>(i)];
      m.f_I_m_s2(k, i) = trace.imu_f_I_m_s2[row][static_cast<std::size_t>(i)];
    }
  }
  return m;
}

std::shared_ptr<const Physics> simulate_physics(const scene::Scene& scene,
                                                const ProgressFn& progress) {
  auto p = std::make_shared<Physics>();
  if (scene.table) {
    sim::RateTableRun run;
    run.seed = scene.seed;
    run.internal_rate_Hz = scene.trial.internal_rate_Hz;
    run.integrator_accuracy = scene.trial.integrator_accuracy;
    p->trace = sim::simulate_rate_table(*scene.table, run);
    p->motion = to_motion_truth(p->trace);
    if (progress) progress(1.0);
    return p;
  }
  p->model = std::make_shared<const sim::RigModel>(scene.rig, scene.trial.release_deg);
  p->trace = p->model->simulate(scene.trial, progress);
  p->constants = p->model->constants();
  p->release_deg = scene.trial.release_deg;
  p->motion = to_motion_truth(p->trace);
  return p;
}

const io::SecondOrderComparison& Physics::second_order() const {
  std::call_once(second_order_once_, [this] {
    if (model) second_order_ = compare_second_order(constants, trace, release_deg);
  });
  return second_order_;
}

std::shared_ptr<const Physics> PhysicsCache::get(const scene::Scene& scene,
                                                 const ProgressFn& progress) {
  // A scene built in code has no key; sharing one entry among such scenes would hand one
  // design's physics to another.
  if (scene.physics_key.empty()) {
    throw std::invalid_argument("PhysicsCache: scene '" + scene.name +
                                "' has no physics_key; load it with scene::load_scene");
  }
  std::shared_ptr<Entry> e;
  {
    const std::lock_guard lock(mutex_);
    auto& slot = entries_[scene.physics_key];
    if (!slot) slot = std::make_shared<Entry>();
    e = slot;
    e->last_use = ++uses_;
    if (max_designs_ > 0 && entries_.size() > max_designs_) {
      auto oldest = entries_.end();
      for (auto it = entries_.begin(); it != entries_.end(); ++it) {
        if (it->second != e &&
            (oldest == entries_.end() || it->second->last_use < oldest->second->last_use)) {
          oldest = it;
        }
      }
      entries_.erase(oldest);  // its waiters keep their Entry and get its physics
    }
  }
  // One simulation per design; a throw leaves the flag unset, so the next caller retries.
  std::call_once(e->once, [&] {
    e->physics = simulate_physics(scene, progress);
    const std::lock_guard lock(mutex_);
    ++simulations_;
  });
  return e->physics;
}

std::size_t PhysicsCache::size() const {
  const std::lock_guard lock(mutex_);
  return entries_.size();
}

std::size_t PhysicsCache::simulations() const {
  const std::lock_guard lock(mutex_);
  return simulations_;
}

}  // namespace gyrorig::pipeline
