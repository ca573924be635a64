#include "simulate_stage.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "commands.hpp"
#include "figure_model.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/rate_table_files.hpp"
#include "gyrorig/io/recording_files.hpp"
#include "gyrorig/io/tilt_files.hpp"
#include "gyrorig/io/truth_files.hpp"
#include "gyrorig/pipeline/rate_table.hpp"
#include "progress.hpp"

namespace gyrorig::app {

namespace {

// --set K=a --set K=b would silently keep b: refused, as a scene file refuses a repeated key.
void refuse_repeated_sets(const std::vector<std::string>& sets) {
  std::map<std::string, std::string> first;
  for (const auto& s : sets) {
    const auto [it, fresh] = first.emplace(s.substr(0, s.find('=')), s);
    if (!fresh) {
      throw InputError("--set " + core::cut(s) + ": " + core::cut(it->first) +
                       " is already set by --set " + core::cut(it->second) +
                       "; give each key once");
    }
  }
}

// What a perfect calibration on the table finds for each gyro: the least-squares line of its
// as-built transfer over the commanded steps (pipeline/rate_table.hpp).
nlohmann::json rate_table_truth(const scene::Scene& scene, const pipeline::SensorsResult& sensors) {
  const auto steps = io::step_windows(sim::table_profile(*scene.table));
  nlohmann::json line = nlohmann::json::object();
  for (const auto& g : sensors.gyro_truth) {
    for (const auto& a : scene.sensors.board.gyro.axes) {
      if (scene.sensors.board.name + "_gyro_" + a.output != g.name) continue;
      line[g.name] = steps.empty()
                         ? g.pivot_scale_V_per_dps
                         : pipeline::line_scale_truth_V_per_dps(g.pivot_scale_V_per_dps, a, steps);
    }
  }
  return {{"line_scale_V_per_dps", line},
          {"definition",
           "the least-squares line of each gyro's as-built transfer over the "
           "commanded steps (position mode: the small-signal scale)"}};
}

}  // namespace

scene::Scene load_scene_with_overrides(const std::string& path,
                                       const std::optional<std::uint64_t>& seed,
                                       const std::vector<std::string>& sets) {
  refuse_repeated_sets(sets);
  std::vector<std::string> overrides = sets;
  if (seed) overrides.push_back("seed=" + std::to_string(*seed));
  return scene::load_scene(path, overrides);
}

double truth_rate_for(const scene::Scene& scene, const std::optional<double>& truth_rate_Hz) {
  const double internal_Hz = scene.trial.internal_rate_Hz;
  const double truth_Hz = truth_rate_Hz.value_or(scene.sensors.logger.sample_rate_Hz);
  if (!(truth_Hz > 0.0) || truth_Hz > internal_Hz || !std::isfinite(truth_Hz)) {
    throw InputError(
        fmt::format("--truth-rate {}: must be above 0 and at most the internal rate "
                    "trial.internal_rate_Hz = {} Hz",
                    truth_Hz, internal_Hz));
  }
  // The table's board columns are Simbody's at the trace's own samples, not a function of the
  // pin angle the pendulum's resampling recomputes them from.
  const double ratio = internal_Hz / truth_Hz;
  if (scene.table && std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    throw InputError(
        fmt::format("--truth-rate {}: the rate table's truth is written at rates that divide "
                    "trial.internal_rate_Hz = {} Hz",
                    truth_Hz, internal_Hz));
  }
  return truth_Hz;
}

void write_simulation(const pipeline::TrialResult& trial, const std::filesystem::path& out_dir,
                      const SimulateOptions& options) {
  const scene::Scene& scene = trial.scene;
  const pipeline::Physics& physics = *trial.physics;
  const pipeline::SensorsResult& sensors = trial.sensors;
  const double truth_Hz = truth_rate_for(scene, options.truth_rate_Hz);
  io::ensure_directory(out_dir);
  io::write_file_atomic(out_dir / io::kTruthCsv,
                        io::truth_csv(sim::resample(physics.trace, truth_Hz)));
  io::write_file_atomic(out_dir / io::kRecordingCsv, io::recording_csv(sensors.recording));
  io::write_file_atomic(out_dir / io::kRecordingJson,
                        io::recording_json(scene, sensors.recording).dump(2) + "\n");
  const sensors::AccelStatic* accel = sensors.accel_static ? &*sensors.accel_static : nullptr;
  io::write_file_atomic(out_dir / io::kPotStaticCsv, io::pot_static_csv(sensors.pot_static, accel));
  if (accel) {
    io::write_file_atomic(out_dir / io::kAccelSixPositionCsv, io::accel_six_position_csv(*accel));
  }
  nlohmann::json sensors_truth = io::sensors_truth_json(
      scene, sensors.recording, sensors.pot_static, sensors.gyro_truth, physics.motion.rate_Hz);
  nlohmann::json truth = io::truth_json(scene, physics.trace, truth_Hz, physics.constants,
                                        physics.second_order(), std::move(sensors_truth));
  if (scene.table) truth["rate_table"] = rate_table_truth(scene, sensors);
  io::write_file_atomic(out_dir / io::kTruthJson, truth.dump(2) + "\n");
  io::write_file_atomic(out_dir / io::kSceneYaml, scene.resolved_yaml);
  if (scene.table) {
    // The commanded profile, the lab's stated input for `gyrorig calibrate DIR`.
    const sim::TableProfile profile = sim::table_profile(*scene.table);
    if (profile.moves.empty()) {
      io::write_file_atomic(out_dir / io::kRateStepsCsv,
                            io::rate_steps_csv(io::step_windows(profile)));
    } else {
      io::write_file_atomic(out_dir / io::kRateTurnsCsv,
                            io::rate_turns_csv(io::turn_windows(profile)));
    }
  }
  if (options.figures && !scene.table) {
    write_model_figure(out_dir, physics.trace, physics.constants, scene.trial.release_deg);
  }
  if (options.frames)
    write_frames(scene, physics.model.get(), physics.trace, out_dir, *options.frames);
}

pipeline::TrialResult simulate_scene(const scene::Scene& scene,
                                     const std::filesystem::path& out_dir,
                                     const SimulateOptions& options) {
  truth_rate_for(scene, options.truth_rate_Hz);
  pipeline::TrialOptions topt;
  topt.calibrate = false;
  pipeline::TrialResult trial;
  {
    Progress progress("simulating " + scene.name);
    topt.progress = [&](double f) { progress.update(f); };
    trial = pipeline::run_trial(scene, topt);
  }
  write_simulation(trial, out_dir, options);
  return trial;
}

}  // namespace gyrorig::app
