#pragma once
// The calibration stage: read a recording folder, calibrate every gyro axis, write
// DIR/calibration.json and the paper's figures. `gyrorig calibrate` and `gyrorig run` call it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "calib_io.hpp"
#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::app {

struct CalibrateOptions {
  InputMapping mapping;                               // what to read (docs/calibrate.md)
  std::optional<std::filesystem::path> mapping_file;  // read first; `mapping` overrides it
  calib::CalibrationOptions method;                   // filter, threshold, bootstrap, seed
  std::optional<std::filesystem::path> out;           // default DIR/calibration.json
  bool camera = false;  // also fit Kc against DIR's frames (app/camera_stage.hpp)
};

// Reads DIR's recording (or the mapped files), calibrates, writes the JSON (atomically; and
// with write_figures the PNG figures, beside it) and returns what it wrote. Throws
// InputError, before writing anything, for any input it cannot calibrate.
nlohmann::json calibrate_directory(const std::filesystem::path& dir,
                                   const CalibrateOptions& options, bool write_figures);

// The calibration JSON of a result (what calibrate_directory writes).
nlohmann::json calibration_json(const LoadedInputs& inputs, const calib::CalibrationResult& result,
                                const calib::CalibrationOptions& method);

// The paper's Table 1 for a calibration JSON: the specification, the calibrated scale factor
// per method with its 95 % interval, ZB, polarity and verdict, one column per gyro axis.
std::string format_table1(const nlohmann::json& calibration);

}  // namespace gyrorig::app
