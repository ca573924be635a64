#pragma once
// Design files for the tests, on the paper scene: a quick one (a 20 s swing, 50 bootstrap
// replicates: a prediction in tens of milliseconds) and the paper's full swing for agreement
// with Monte Carlo.
#include <filesystem>
#include <string>

#include "gyrorig/design/design_file.hpp"
#include "gyrorig/scene/scene.hpp"

namespace gyrorig::testing {

inline std::filesystem::path design_scenes_dir() {
  return std::filesystem::path(scene::default_scene_path()).parent_path();
}

// Lines 1-2 the header, set: from line 3, variables from line 6.
inline const std::string kQuickDesignHead =
    "design: {name: quick}\n"
    "base: paper_idg300.yaml\n"
    "set:\n"
    "  trial.max_duration_s: 20\n"
    "  calibrate.bootstrap_replicates: 50\n"
    "variables:\n"
    "  sensors.pot_static.trials: {min: 3, max: 12, integer: true}\n";

inline std::string quick_design(const std::string& constraints = "",
                                const std::string& confirm = "confirm: {top: 2, seeds: 4}\n") {
  return kQuickDesignHead + constraints +
         "objective: {minimize: combined_uncertainty_pct}\n"
         "search:\n"
         "  global: {algorithm: GN_DIRECT_L, evaluations: 6}\n"
         "  local: {algorithm: LN_NELDERMEAD, evaluations: 4}\n" +
         confirm;
}

// quick_design with two objectives, Kc's uncertainty against the time on the rig: more passes
// lower the one and raise the other.
inline std::string quick_front_design(int front_points) {
  const std::string one = "objective: {minimize: combined_uncertainty_pct}";
  std::string text = quick_design();
  text.replace(text.find(one), one.size(),
               "objective: {minimize: [combined_uncertainty_pct, time_on_rig_s], front_points: " +
                   std::to_string(front_points) + "}");
  return text;
}

inline design::DesignSpec read_test_design(const std::string& text) {
  return design::read_design_text(text, "d.yaml", design_scenes_dir());
}

}  // namespace gyrorig::testing
