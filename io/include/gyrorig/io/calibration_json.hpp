#pragma once
// calibration.json (docs/calibrate.md "calibration.json"): the estimates with their 95 %
// intervals, ZB, delay, polarity and verdict per gyro, the potentiometer's calibration, the
// ZPLP design and the pendulum's identification.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::io {

// Where the calibration's inputs came from, by file name (the same names for a trial
// calibrated in memory, so both give the same file).
struct CalibrationSources {
  std::string recording = "recording.csv";
  std::optional<std::string> metadata;    // recording.json, when read
  std::optional<std::string> pot_static;  // pot_static.csv, when read
  std::string units = "V";                // the mapping's: V, counts or dps
  std::optional<std::string> pot_units;   // with units dps: the pot's (V or counts)
  std::string output_unit = "V";          // the gyros': V, or dps (io/output_unit.hpp)
  long rows = 0;
  std::vector<std::string> gyro_columns;      // the column of each calibrated gyro, in order
  std::optional<std::string> encoder_column;  // the encoder's counts, when calibrated against
};

nlohmann::json calibration_json(const CalibrationSources& sources,
                                const calib::CalibrationResult& result,
                                const calib::CalibrationOptions& options);

// A number, or null where it is not finite (JSON has no NaN or infinity).
nlohmann::json number_or_null(double v);

// One estimate: value, std_error, ci95, uncertainty, dof (null where not finite).
nlohmann::json estimate_json(const calib::Estimate& e);

}  // namespace gyrorig::io
