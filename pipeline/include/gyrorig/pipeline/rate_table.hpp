#pragma once
// The rate table's calibration of a recording: the commanded profile beside it (rate_steps.csv
// or rate_turns.csv), then every gyro channel the IEEE way (calib/rate_steps.hpp) and judged
// against its datasheet. docs/campaigns.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/calib/rate_steps.hpp"
#include "gyrorig/calib/verdict.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sim/rate_table.hpp"

namespace gyrorig::pipeline {

struct RateTableProfile {
  std::vector<calib::RateStepWindow> steps;  // rate mode
  std::vector<calib::TurnWindow> turns;      // position mode
  std::vector<std::filesystem::path> files;  // what was read (empty in memory)
};

// DIR's commanded profile; none when DIR has neither file (a pendulum's recording). Throws
// core::InputError for a bad file, or when both are there.
std::optional<RateTableProfile> load_rate_table_profile(const std::filesystem::path& dir);

// The same windows from the profile a scene commands (what simulate writes beside it).
RateTableProfile rate_table_profile(const sim::TableProfile& profile);

struct RateTableGyro {
  std::string name;
  std::optional<calib::RateStepFit> steps;
  std::optional<calib::TurnsFit> turns;
  calib::Verdict verdict;
};

// Every gyro of `input` against the profile. Throws core::InputError for windows the
// recording cannot fill (calib/rate_steps.hpp).
std::vector<RateTableGyro> calibrate_rate_table(const calib::CalibrationInput& input,
                                                const RateTableProfile& profile);

// What a perfect rate-step calibration of a gyro finds (truth.json's rate_table section): the
// least-squares line over the steps' rates of the as-built transfer, pivot_scale (x + k x^3)
// with the scale asymmetry, since the IEEE scale factor is that line's slope, not the
// small-signal one. `pivot_scale_V_per_dps` is the channel's along the table axis.
double line_scale_truth_V_per_dps(double pivot_scale_V_per_dps, const sensors::GyroAxisSpec& axis,
                                  const std::vector<calib::RateStepWindow>& steps);

// What the position method (calib::fit_turns over the table's out-and-back moves) finds on
// the as-built transfer without noise, in the gyro's own rate sign: the two moves' integrals
// differ by 2 pivot_scale (A + k3 integral of omega^3), since the asymmetry's (1 +- a/2) and
// every even term (the g-sensitivity's centripetal input, the bias) cancel between moves of
// equal profile. Over a move of raised-cosine ramps R and hold H at rate r, omega^3
// integrates to r^3 (H + 5 R / 8) and omega to r (H + R), so the scale is
// pivot_scale (1 + k3 r^2 (H + 5 R / 8) / (H + R)).
double position_scale_truth_V_per_dps(double pivot_scale_V_per_dps,
                                      const sensors::GyroAxisSpec& axis,
                                      const sim::RateTableSpec& table);

}  // namespace gyrorig::pipeline
