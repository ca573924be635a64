#pragma once
// The rate table's commanded profile beside a recording: what the lab set the table to, a
// stated input like the pot's static table (never the truth). rate_steps.csv holds each
// step's stable window (rate mode), rate_turns.csv each move of whole turns with the rests
// either side (position mode). Layouts in docs/formats.md.
#include <filesystem>
#include <string>
#include <vector>

#include "gyrorig/calib/rate_steps.hpp"
#include "gyrorig/sim/rate_table.hpp"

namespace gyrorig::io {

inline constexpr const char* kRateStepsCsv = "rate_steps.csv";
inline constexpr const char* kRateTurnsCsv = "rate_turns.csv";

// The windows the estimate takes from a commanded profile: each step's stable window, and
// each move of whole turns with its window reaching half way into the rests either side.
std::vector<calib::RateStepWindow> step_windows(const sim::TableProfile& profile);
std::vector<calib::TurnWindow> turn_windows(const sim::TableProfile& profile);

// rate_steps.csv: rate_dps,t0_s,t1_s; rate_turns.csv: angle_deg,t0_s,t1_s; one row a window,
// in the shortest text that reads back as the same number.
std::string rate_steps_csv(const std::vector<calib::RateStepWindow>& windows);
std::string rate_turns_csv(const std::vector<calib::TurnWindow>& windows);

// Read back, checked: finite values, t1_s after t0_s, windows in time order without overlap,
// a nonzero angle a whole number of turns. Throws core::InputError naming file, line, column.
std::vector<calib::RateStepWindow> read_rate_steps(const std::filesystem::path& file);
std::vector<calib::TurnWindow> read_rate_turns(const std::filesystem::path& file);

}  // namespace gyrorig::io
