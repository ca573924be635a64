#pragma once
// The calibration stage: read a recording folder, calibrate every gyro axis, write
// DIR/calibration.json and the paper's figures. `gyrorig calibrate` and `gyrorig run` call it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "camera_stage.hpp"
#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/io/mapping_file.hpp"
#include "gyrorig/pipeline/calibration_inputs.hpp"
#include "text_tables.hpp"

namespace gyrorig::app {

struct CalibrateOptions {
  io::InputMapping mapping;                           // what to read (docs/calibrate.md)
  std::optional<std::filesystem::path> mapping_file;  // read first; `mapping` overrides it
  calib::CalibrationOptions method;                   // filter, threshold, bootstrap, seed
  // Default DIR/calibration.json; the figures go beside it, and its folder is published as a
  // whole (io/output_folder.hpp).
  std::optional<std::filesystem::path> out;
  // Also fit Kc against DIR's frames, and put every time on the camera's clock first
  // (app/camera_stage.hpp).
  bool camera = false;
};

// Reads DIR's recording (or the mapped files), calibrates, writes the JSON (atomically; and
// with write_figures the PNG figures, beside it) and returns what it wrote. Throws
// InputError, before writing anything, for any input it cannot calibrate.
nlohmann::json calibrate_directory(const std::filesystem::path& dir,
                                   const CalibrateOptions& options, bool write_figures);

// calib::calibrate, its InputError prefixed with the recording's path.
calib::CalibrationResult calibrate_inputs(const pipeline::LoadedInputs& inputs,
                                          const calib::CalibrationOptions& method);

// Writes the calibration JSON `out` for a calibration already made, with the logger's clock
// and the camera fit against DIR's frames when `camera` is given and, with write_figures, the
// PNG figures beside it; returns the JSON.
nlohmann::json write_calibration(const std::filesystem::path& dir, const std::filesystem::path& out,
                                 const pipeline::LoadedInputs& inputs,
                                 const calib::CalibrationResult& result,
                                 const CalibrateOptions& options, bool write_figures,
                                 const CameraEvidence* camera = nullptr);

}  // namespace gyrorig::app
