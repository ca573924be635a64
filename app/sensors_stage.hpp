#pragma once
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/motion_truth.hpp"

namespace gyrorig::app {

// Runs every sensor of the scene on the motion truth and the logger on their outputs, and
// writes out_dir/recording.csv, recording.json and pot_static.csv (formats: docs/formats.md).
// Returns truth.json's "sensors" section: every as-built parameter of every channel.
nlohmann::json record_sensors(const scene::Scene& scene, const sensors::MotionTruth& motion,
                              std::uint64_t seed, const std::filesystem::path& out_dir);

}  // namespace gyrorig::app
