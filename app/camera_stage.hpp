#pragma once
// The camera as a third angle reference for `gyrorig calibrate --camera` (issue 5): the
// optical tracker's angle from DIR's frames, against which calib::camera_scale fits each
// gyro's Kc in the integrated form (docs/calibrate.md "Camera reference"), and the outside
// clock whose frame times show the logger's clock rate (calib::fit_logger_clock).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/calib/camera_reference.hpp"
#include "gyrorig/calib/logger_clock.hpp"
#include "gyrorig/pipeline/calibration_inputs.hpp"
#include "render_stage.hpp"

namespace gyrorig::app {

// Throws InputError naming the first of DIR/frames.csv, DIR/camera.json, DIR/frames/ that is
// missing, and how to make them. Cheap, so the command can fail before calibrating.
void require_camera_files(const std::filesystem::path& dir);

// What the camera gives before anything is calibrated: the tracked angle of every frame on
// the camera's clock, and the logger's clock timed against it (issue 20, item 8).
struct CameraEvidence {
  OpticalTrack track;
  calib::LoggerClock clock;
};

// Tracks DIR's frames and fits the logger's clock to them through the recording's pot.
// Throws InputError, naming frames.csv, for frames it cannot track or time the logger by.
CameraEvidence camera_evidence(const std::filesystem::path& dir,
                               const pipeline::LoadedInputs& inputs);

struct CameraCalibration {
  std::string gyro;  // calibration.json gyros.<name>
  calib::CameraScale scale;
};

// Fits every calibrated gyro of `result` against the tracked angle, with the zero bias at rest
// and the gyro delay the main pipeline found; `inputs` must already be on the camera's clock
// (calib::on_outside_clock). Throws InputError, naming DIR's frames.csv, for frames it cannot
// calibrate on.
std::vector<CameraCalibration> calibrate_against_camera(const std::filesystem::path& dir,
                                                        const OpticalTrack& track,
                                                        const pipeline::LoadedInputs& inputs,
                                                        const calib::CalibrationResult& result);

// What gyros.<name>.scale_V_per_dps.camera of calibration.json holds beside the estimate
// (value, std_error, ci95...): frame counts, the fit's noise parts.
nlohmann::json camera_json(const calib::CameraScale& scale);

// calibration.json's logger_clock: the logger's rate against the camera's and what it rests on.
nlohmann::json logger_clock_json(const calib::LoggerClock& clock);

}  // namespace gyrorig::app
