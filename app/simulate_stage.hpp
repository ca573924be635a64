#pragma once
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/motion_truth.hpp"
#include "gyrorig/sim/rig_model.hpp"
#include "render_stage.hpp"

namespace gyrorig::app {

struct SimulateOptions {
  std::optional<double> truth_rate_Hz;  // default: the logger's sample rate
  // Also render frames beside the recording (last, after every other file is written).
  std::optional<RenderOptions> frames;
};

// Loads a scene with the command line's --seed and --set applied (the seed goes in as an
// override so scene.yaml records it). Throws scene::SceneError on bad input.
scene::Scene load_scene_with_overrides(const std::string& path,
                                       const std::optional<std::uint64_t>& seed,
                                       const std::vector<std::string>& sets);

// Copies the physics truth into what sensors/ takes.
sensors::MotionTruth to_motion_truth(const sim::TruthTrace& trace);

// The whole of `gyrorig simulate` after the scene is loaded: physics, truth files, sensors,
// recording, then frames when asked (throws renders::GlUnavailable, with every other file
// already written, when OpenGL cannot be had). Returns truth.json's content.
nlohmann::json simulate_scene(const scene::Scene& scene, const std::filesystem::path& out_dir,
                              const SimulateOptions& options);

}  // namespace gyrorig::app
