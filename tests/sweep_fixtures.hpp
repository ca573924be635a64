#pragma once
// Sweep files for the tests, written into a temporary folder, on the paper scene cut short
// (trial.max_duration_s in the grid) so that a case takes tens of milliseconds.
#include <filesystem>
#include <fstream>
#include <string>

#include "gyrorig/scene/scene.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::testing {

inline std::string paper_scene(const std::string& file = "paper_idg300.yaml") {
  return (std::filesystem::path(scene::default_scene_path()).parent_path() / file).string();
}

// 2 points (the gyro's noise: only the sensors differ) x 2 seeds on a 20 s swing, 50 bootstrap
// replicates: 4 cases, one physics.
inline const char* const kSmallSweep =
    "seeds: 2\n"
    "grid:\n"
    "  trial.max_duration_s: [20]\n"
    "  calibrate.bootstrap_replicates: [50]\n"
    "  sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: [0.01, 0.03]\n";

// Two rig designs (physics per point) x 2 seeds on a 20 s swing: 4 cases.
inline const char* const kRigSweep =
    "seeds: 2\n"
    "grid:\n"
    "  trial.max_duration_s: [20]\n"
    "  calibrate.bootstrap_replicates: [50]\n"
    "  rig.pivot.viscous_Nms_per_rad: [0.001, 0.004]\n";

// Writes `body` to DIR/NAME after a header naming the sweep and its base (the paper scene).
inline std::string write_sweep(const TempDir& dir, const std::string& body,
                               const std::string& name = "s.yaml") {
  const auto path = dir.path() / name;
  std::ofstream(path) << "sweep: {name: t}\nbase: " << paper_scene() << "\n" << body;
  return path.string();
}

}  // namespace gyrorig::testing
