// The physics' lower limit (issue 23, "Physics"): the exact 1-DOF reduction of the paper rig,
// I theta'' = -m g d sin(theta - rest) - c theta' - k theta' |theta'| - T_c sign(theta'),
// by classic RK4 at the truth trace's own 0.5 ms, with the same outputs per sample as
// RigModel::simulate (t, theta, omega, alpha and the IMU's two vectors), over the same minute
// as bench_sim's BM_Swing60s/7 (the default accuracy, 1e-7; /6 was the default until
// 2026-12-25). scripts/bench.sh prints BM_Swing60s/7 over this as "physics
// against its 1-DOF limit". The counter max_dtheta_rad is how far this swing drifts from
// Simbody's over the minute: small means the two integrate the same motion.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sim/rig_model.hpp"

namespace {

using gyrorig::sim::RigModel;
using gyrorig::sim::RigSpec;
using gyrorig::sim::TrialSpec;
using gyrorig::sim::TruthTrace;

// The paper rig's constants, as the built Simbody model reports them.
struct OneDof {
  double inertia_kg_m2 = 0.0;
  double mgd_Nm = 0.0;
  double rest_rad = 0.0;
  double viscous_Nms_per_rad = 0.0;
  double drag_Nms2_per_rad2 = 0.0;
  double coulomb_Nm = 0.0;

  double alpha(double theta_rad, double omega_rad_s) const {
    const double friction_Nm = omega_rad_s > 0 ? coulomb_Nm : omega_rad_s < 0 ? -coulomb_Nm : 0;
    const double torque_Nm = -mgd_Nm * std::sin(theta_rad - rest_rad) -
                             viscous_Nms_per_rad * omega_rad_s -
                             drag_Nms2_per_rad2 * omega_rad_s * std::abs(omega_rad_s) - friction_Nm;
    return torque_Nm / inertia_kg_m2;
  }
};

OneDof one_dof(const RigModel& model) {
  const auto& c = model.constants();
  const auto& pivot = model.spec().pivot;
  return {c.inertia_pivot_kg_m2,
          c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m,
          gyrorig::core::deg_to_rad(c.rest_angle_deg),
          pivot.viscous_Nms_per_rad,
          pivot.air_drag_Nms2_per_rad2,
          pivot.coulomb_Nm};
}

// bench_sim's minute: released at once, 60 s, no stop rule.
TrialSpec minute() {
  TrialSpec t;
  t.rest_s = 0.0;
  t.max_duration_s = 60.0;
  t.stop_amplitude_deg = 0.0;
  return t;
}

TruthTrace swing(const OneDof& p, const RigModel& model, const TrialSpec& trial) {
  const double h_s = 1.0 / trial.internal_rate_Hz;
  const auto n = static_cast<std::size_t>(std::llround(trial.max_duration_s / h_s)) + 1;
  TruthTrace tr;
  tr.rate_Hz = trial.internal_rate_Hz;
  tr.imu_geometry = model.imu_geometry();
  tr.t_s.resize(n);
  tr.theta_rad.resize(n);
  tr.omega_rad_s.resize(n);
  tr.alpha_rad_s2.resize(n);
  tr.imu_w_I_rad_s.resize(n);
  tr.imu_f_I_m_s2.resize(n);
  double theta = gyrorig::core::deg_to_rad(trial.release_deg), omega = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double alpha = p.alpha(theta, omega);
    tr.t_s[k] = static_cast<double>(k) * h_s;
    tr.theta_rad[k] = theta;
    tr.omega_rad_s[k] = omega;
    tr.alpha_rad_s2[k] = alpha;
    const auto m = gyrorig::sim::imu_motion(tr.imu_geometry, theta, omega, alpha);
    tr.imu_w_I_rad_s[k] = m.w_I_rad_s;
    tr.imu_f_I_m_s2[k] = m.f_I_m_s2;
    const double k1t = omega, k1w = alpha;
    const double k2t = omega + 0.5 * h_s * k1w, k2w = p.alpha(theta + 0.5 * h_s * k1t, k2t);
    const double k3t = omega + 0.5 * h_s * k2w, k3w = p.alpha(theta + 0.5 * h_s * k2t, k3t);
    const double k4t = omega + h_s * k3w, k4w = p.alpha(theta + h_s * k3t, k4t);
    theta += h_s / 6.0 * (k1t + 2 * k2t + 2 * k3t + k4t);
    omega += h_s / 6.0 * (k1w + 2 * k2w + 2 * k3w + k4w);
  }
  return tr;
}

void BM_OneDofRk4(benchmark::State& state) {
  const RigModel model{RigSpec{}};
  const OneDof p = one_dof(model);
  const TrialSpec trial = minute();
  TruthTrace tr;
  for (auto _ : state) {
    tr = swing(p, model, trial);
    benchmark::DoNotOptimize(tr.theta_rad.data());
  }
  const TruthTrace simbody = model.simulate(trial);
  double worst_rad = 0.0;
  for (std::size_t k = 0; k < std::min(tr.size(), simbody.size()); ++k)
    worst_rad = std::max(worst_rad, std::abs(tr.theta_rad[k] - simbody.theta_rad[k]));
  state.counters["samples"] = static_cast<double>(tr.size());
  state.counters["max_dtheta_rad"] = worst_rad;
}
BENCHMARK(BM_OneDofRk4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
