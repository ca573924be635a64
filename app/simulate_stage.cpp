#include "simulate_stage.hpp"

#include <fmt/format.h>

#include <cmath>

#include "atomic_file.hpp"
#include "commands.hpp"
#include "figure_model.hpp"
#include "gyrorig/sim/second_order_model.hpp"
#include "progress.hpp"
#include "sensors_stage.hpp"

namespace gyrorig::app {

namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

std::string truth_csv(const sim::TruthTrace& t) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out),
                 "t_s,theta_deg,omega_dps,alpha_dps2,imu_wx_dps,imu_wy_dps,imu_wz_dps,"
                 "imu_fx_m_s2,imu_fy_m_s2,imu_fz_m_s2\n");
  // Adding 0.0 turns -0 into 0, so a value at rest reads the same whatever its sign history.
  const auto deg = [](double rad) { return rad * kDegPerRad + 0.0; };
  for (std::size_t k = 0; k < t.size(); ++k) {
    const auto& w = t.imu_w_I_rad_s[k];
    const auto& f = t.imu_f_I_m_s2[k];
    // 10 significant digits: far below any sensor's resolution, and stable text.
    fmt::format_to(std::back_inserter(out),
                   "{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},"
                   "{:.10g}\n",
                   t.t_s[k], deg(t.theta_rad[k]), deg(t.omega_rad_s[k]), deg(t.alpha_rad_s2[k]),
                   deg(w[0]), deg(w[1]), deg(w[2]), f[0] + 0.0, f[1] + 0.0, f[2] + 0.0);
  }
  return fmt::to_string(out);
}

// The paper's linear model against the nonlinear Simbody run, in numbers: how far the
// approximation drifts over the first swings and over the whole trial.
nlohmann::json compare_second_order(const sim::RigConstants& c, const sim::TruthTrace& trace,
                                    double release_deg) {
  const auto model = sim::SecondOrderModel::from_rig(c, release_deg / kDegPerRad);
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
  return {
      {"omega_n_rad_s", model.omega_n_rad_s()},
      {"zeta", model.zeta()},
      {"damped_period_s", model.damped_period_s()},
      {"compared_first_s", first_s},
      {"theta_rms_error_first_deg", n_first ? std::sqrt(sq_first / double(n_first)) : 0.0},
      {"theta_max_error_first_deg", max_first},
      {"theta_max_error_deg", max_all},
  };
}

}  // namespace

scene::Scene load_scene_with_overrides(const std::string& path,
                                       const std::optional<std::uint64_t>& seed,
                                       const std::vector<std::string>& sets) {
  std::vector<std::string> overrides = sets;
  if (seed) overrides.push_back("seed=" + std::to_string(*seed));
  return scene::load_scene(path, overrides);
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
    for (int i = 0; i < 3; ++i) {
      m.w_I_rad_s(k, i) =
          trace.imu_w_I_rad_s[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
      m.f_I_m_s2(k, i) =
          trace.imu_f_I_m_s2[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
    }
  }
  return m;
}

nlohmann::json simulate_scene(const scene::Scene& scene, const std::filesystem::path& out_dir,
                              const SimulateOptions& options) {
  const double internal_Hz = scene.trial.internal_rate_Hz;
  const double truth_Hz = options.truth_rate_Hz.value_or(scene.sensors.logger.sample_rate_Hz);
  if (!(truth_Hz > 0.0) || truth_Hz > internal_Hz || !std::isfinite(truth_Hz)) {
    throw InputError(
        fmt::format("--truth-rate {}: must be above 0 and at most the internal rate "
                    "trial.internal_rate_Hz = {} Hz",
                    truth_Hz, internal_Hz));
  }
  ensure_directory(out_dir);

  const sim::RigModel model(scene.rig, scene.trial.release_deg);
  sim::TruthTrace trace;
  {
    Progress progress("simulating " + scene.name);
    trace = model.simulate(scene.trial, [&](double f) { progress.update(f); });
  }
  const sim::TruthTrace truth_out = sim::resample(trace, truth_Hz);
  write_file_atomic(out_dir / "truth.csv", truth_csv(truth_out));

  nlohmann::json sensors_truth = record_sensors(scene, to_motion_truth(trace), scene.seed, out_dir);

  const sim::RigConstants& c = model.constants();
  nlohmann::json truth = {
      {"format", "gyrorig-truth/1"},
      {"scene", scene.name},
      {"scene_file", scene.file},
      {"seed", scene.seed},
      {"release_deg", scene.trial.release_deg},
      {"release_t_s", trace.release_t_s},
      {"duration_s", trace.t_s.empty() ? 0.0 : trace.t_s.back()},
      {"stop_t_s", trace.stop_t_s},
      {"stopped_by_amplitude", trace.stopped_by_amplitude},
      {"internal_rate_Hz", trace.rate_Hz},
      {"truth_rate_Hz", truth_Hz},
      {"mass_kg", c.mass_kg},
      {"com_distance_m", c.com_distance_m},
      {"inertia_pivot_kg_m2", c.inertia_pivot_kg_m2},
      {"gravity_effective_m_s2", c.gravity_effective_m_s2},
      {"omega_n_rad_s", c.omega_n_rad_s},
      {"zeta", c.zeta},
      {"damped_period_s", c.damped_period_s},
      {"rest_angle_deg", c.rest_angle_deg},
      {"second_order_model", compare_second_order(c, trace, scene.trial.release_deg)},
      {"sensors", sensors_truth},
      {"resolved_scene_yaml", scene.resolved_yaml},
  };
  write_file_atomic(out_dir / "truth.json", truth.dump(2) + "\n");
  write_file_atomic(out_dir / "scene.yaml", scene.resolved_yaml);
  write_model_figure(out_dir, trace, c, scene.trial.release_deg);
  if (options.frames) write_frames(scene, model, trace, out_dir, *options.frames);
  return truth;
}

}  // namespace gyrorig::app
