#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/pipeline/trial.hpp"
#include "gyrorig/scene/scene.hpp"
#include "render_stage.hpp"

namespace gyrorig::app {

struct SimulateOptions {
  std::optional<double> truth_rate_Hz;  // default: the logger's sample rate
  // Also render frames beside the recording (last, after every other file is written).
  std::optional<RenderOptions> frames;
  bool figures = true;  // fig_model_vs_simbody.png
};

// Loads a scene with the command line's --seed and --set applied (the seed goes in as an
// override so scene.yaml records it). Throws core::InputError on bad input.
scene::Scene load_scene_with_overrides(const std::string& path,
                                       const std::optional<std::uint64_t>& seed,
                                       const std::vector<std::string>& sets);

// Checks --truth-rate against the scene before anything runs; returns the rate to use.
double truth_rate_for(const scene::Scene& scene, const std::optional<double>& truth_rate_Hz);

// Writes what `gyrorig simulate` writes for a trial already run in memory: truth.csv,
// recording.csv, recording.json, pot_static.csv, truth.json, scene.yaml, the model figure,
// then frames when asked (throws renders::GlUnavailable, with every other file already
// written, when OpenGL cannot be had).
void write_simulation(const pipeline::TrialResult& trial, const std::filesystem::path& out_dir,
                      const SimulateOptions& options);

// The whole of `gyrorig simulate` after the scene is loaded: run_trial without calibration,
// then write_simulation.
pipeline::TrialResult simulate_scene(const scene::Scene& scene,
                                     const std::filesystem::path& out_dir,
                                     const SimulateOptions& options);

}  // namespace gyrorig::app
