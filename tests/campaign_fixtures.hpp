#pragma once
// Campaign files for the tests, written into a temporary folder over the shipped rate-table
// scene, with four short steps (3 s dwells, 1 s settle margins) so that a trial takes a
// fraction of a second.
#include <filesystem>
#include <fstream>
#include <string>

#include "gyrorig/scene/scene.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::testing {

inline std::string shipped_scene(const std::string& file) {
  return (std::filesystem::path(scene::default_scene_path()).parent_path() / file).string();
}

inline const char* const kShortSteps =
    "[{rate_dps: 50, ramp_s: 1, dwell_s: 3}, {rate_dps: -50, ramp_s: 1, dwell_s: 3}, "
    "{rate_dps: 150, ramp_s: 1, dwell_s: 3}, {rate_dps: -150, ramp_s: 1, dwell_s: 3}]";

// Two short mountings of the Y gyro, up and down the table's axis, two repeats each.
inline std::string two_mountings() {
  return std::string("sessions:\n  - {name: y_up, rig: rate_table, mounting: y, steps: ") +
         kShortSteps +
         "}\n  - {name: y_down, rig: rate_table, mounting: -y, steps: " + kShortSteps + "}\n";
}

// The six mountings (±x, ±y, ±z) with the short steps: the misalignment matrix's input.
inline std::string six_mountings() {
  std::string body = "sessions:\n";
  for (const char* m : {"x", "-x", "y", "-y", "z", "-z"}) {
    body += std::string("  - {name: m") + (m[0] == '-' ? std::string("n") + (m + 1) : m) +
            ", rig: rate_table, mounting: " + m + ", steps: " + kShortSteps + "}\n";
  }
  return body;
}

// The Y gyro's short steps up the table's axis beside two position-mode sessions (2 turns
// each way at 120 deg/s, up and down the axis): the position method's trials.
inline std::string steps_and_turns() {
  return std::string("sessions:\n  - {name: y_up, rig: rate_table, mounting: y, steps: ") +
         kShortSteps +
         "}\n  - {name: y_turns, rig: rate_table, mounting: y, turns: 2, turn_rate_dps: 120, "
         "turn_ramp_s: 1}\n  - {name: y_turns_down, rig: rate_table, mounting: -y, turns: 2, "
         "turn_rate_dps: 120, turn_ramp_s: 1}\n";
}

// Writes DIR/NAME: the header, the base (the shipped rate-table scene), seed and repeats,
// then `body` (the sessions, and anything a test adds).
inline std::string write_campaign(const TempDir& dir, const std::string& body,
                                  const std::string& name = "c.yaml") {
  const auto path = dir.path() / name;
  std::ofstream(path) << "campaign: {name: t, description: a test}\nbase: "
                      << shipped_scene("rate_table_idg300.yaml") << "\nseed: 7\nrepeats: 2\n"
                      << body;
  return path.string();
}

}  // namespace gyrorig::testing
