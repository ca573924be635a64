#pragma once
// The camera as a third angle reference for `gyrorig calibrate --camera` (issue 5): the
// optical tracker's angle from DIR's frames, against which calib::camera_scale fits each
// gyro's Kc in the integrated form (docs/calibrate.md "Camera reference").
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/calib/camera_reference.hpp"
#include "gyrorig/pipeline/calibration_inputs.hpp"

namespace gyrorig::app {

// Throws InputError naming the first of DIR/frames.csv, DIR/camera.json, DIR/frames/ that is
// missing, and how to make them. Cheap, so the command can fail before calibrating.
void require_camera_files(const std::filesystem::path& dir);

struct CameraCalibration {
  std::string gyro;  // calibration.json gyros.<name>
  calib::CameraScale scale;
};

// Tracks every frame of DIR and fits every calibrated gyro of `result` against the optical
// angle, with the zero bias at rest and the gyro delay the main pipeline found. Throws
// InputError for missing or unreadable frame files and for frames it cannot calibrate on.
std::vector<CameraCalibration> calibrate_against_camera(const std::filesystem::path& dir,
                                                        const pipeline::LoadedInputs& inputs,
                                                        const calib::CalibrationResult& result);

// What gyros.<name>.scale_V_per_dps.camera of calibration.json holds beside the estimate
// (value, std_error, ci95...): frame counts, the fit's noise parts.
nlohmann::json camera_json(const calib::CameraScale& scale);

}  // namespace gyrorig::app
