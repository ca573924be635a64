#pragma once
// The campaign file (every key: scenes/campaigns/README.md):
//
//   campaign: {name: rate_table_idg300, description: ...}   # name a plain file name
//   base: ../rate_table_idg300.yaml    # relative to this file: the board and its sensors
//   seed: 1                            # the campaign's seed (--seed overrides it)
//   repeats: 3                         # default for sessions
//   sessions:
//     - {name: y_up, rig: rate_table, mounting: y}        # steps: the scene's unless given
//     - {name: y_down, rig: rate_table, mounting: -y, repeats: 2, steps: [{rate_dps: 10}, ...]}
//     - {name: y_turns, rig: rate_table, mounting: y, turns: 3, turn_rate_dps: 90}  # position
//     - {name: yr, rig: pendulum, scene: ../paper_idg500.yaml, release_deg: [-30, -40]}
//   calibrate: {zero_rate_scale: true}   # optional: the pendulum sessions' calibration
//
// Every session's scene is loaded and checked when the file is read, before any trial runs;
// a bad file is a core::InputError "FILE:LINE: key: message".
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"

#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sim/rate_table_spec.hpp"

namespace gyrorig::campaign {

enum class Rig { kRateTable, kPendulum };
const char* to_string(Rig rig);

inline constexpr std::size_t kMaxRepeats = 100;
inline constexpr std::size_t kMaxSessions = 100;
inline constexpr std::size_t kMaxReleases = 20;
inline constexpr std::size_t kMaxSteps = 200;
inline constexpr int kMaxTurns = 100;             // whole turns each way of a position-mode session
inline constexpr std::size_t kMaxTrials = 10000;  // sessions x repeats x releases

struct Session {
  std::string name;  // a plain file name: the session's figures are named by it
  int line = 0;      // in the campaign file
  Rig rig = Rig::kRateTable;
  std::string scene;  // its scene's path: the session's `scene`, else the base
  std::size_t repeats = 1;
  // The rate table: the board's axis along the table's (given, or the scene's) and the steps
  // (given, or the scene's).
  sim::TableAxis mounting = sim::TableAxis::kZ;
  std::optional<std::vector<sim::RateStep>> steps;
  // Or position mode: whole turns each way (given, or the scene's when it is in position mode
  // and the session gives no steps), with the turn rate and ramp given or the scene's.
  std::optional<int> turns;
  std::optional<double> turn_rate_dps, turn_ramp_s;
  bool position_mode() const { return rig == Rig::kRateTable && turns.has_value(); }
  // The pendulum: the release angles (given, or the scene's one).
  std::vector<double> release_deg;
  scene::Scene loaded;  // the scene with the session applied (its seed the scene's)

  // The --set assignments that make the session's scene from its file; with `release` the
  // pendulum's release angle, else the first.
  std::vector<std::string> overrides(std::size_t release = 0) const;
  std::size_t releases() const { return rig == Rig::kPendulum ? release_deg.size() : 1; }
};

struct CampaignSpec {
  std::string file;  // the campaign file
  std::string text;  // as read, for campaign.json
  std::string name, description;
  std::string base;  // the base scene's path (resolved against the campaign file's folder)
  std::uint64_t seed = 1;
  std::size_t repeats = 1;
  std::vector<Session> sessions;
  // The pendulum sessions' calibration (`calibrate:`, the options a sweep's `calibrate.` keys
  // name); each trial's seed is its own. `calibrate_given`: the keys given, as written, for
  // the certificate's procedure.
  calib::CalibrationOptions calibration;
  std::vector<std::pair<std::string, std::string>> calibrate_given;
  std::size_t trials() const;
};

// The scene of a session, as a trial runs it: overrides applied, the cross-axis mounting
// allowed (scene::LoadOptions). Throws what scene::load_scene throws.
scene::Scene session_scene(const Session& session, std::size_t release,
                           const std::vector<std::string>& more_overrides = {});

// Reads and checks a campaign file. Throws core::InputError naming the file, line and key.
CampaignSpec read_campaign_file(const std::string& path);

}  // namespace gyrorig::campaign
