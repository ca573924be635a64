#include "calibrate_stage.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "camera_stage.hpp"
#include "commands.hpp"
#include "figures_calib.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/calibration_json.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "progress.hpp"
#include "publish.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;
using nlohmann::json;

calib::CalibrationResult calibrate_inputs(const pipeline::LoadedInputs& li,
                                          const calib::CalibrationOptions& method) {
  try {
    return calib::calibrate(li.input, method);
  } catch (const core::InputError& e) {
    throw InputError(li.recording_where + ": " + e.what());
  }
}

json write_calibration(const fs::path& dir, const fs::path& out, const pipeline::LoadedInputs& li,
                       const calib::CalibrationResult& result, const CalibrateOptions& options,
                       bool write_figures) {
  json j = io::calibration_json(li.sources, result, options.method);
  if (options.camera) {
    for (const auto& c : calibrate_against_camera(dir, li, result)) {
      json cam = io::estimate_json(c.scale.kc_V_per_dps);
      cam.update(camera_json(c.scale));
      j["gyros"][c.gyro]["scale_V_per_dps"]["camera"] = cam;
    }
  }
  j["figures"] = json::array();
  if (write_figures) {
    Progress progress("figures");
    const auto files =
        write_calibration_figures(out.parent_path().empty() ? fs::path(".") : out.parent_path(),
                                  li.input, result, [&](double f) { progress.update(f); });
    progress.done();
    for (const auto& f : files) j["figures"].push_back(f.filename().string());
  }
  io::write_file_atomic(out, j.dump(2) + "\n");
  return j;
}

json calibrate_directory(const fs::path& dir, const CalibrateOptions& options, bool write_figures) {
  const fs::path target = options.out.value_or(dir / io::kCalibrationJson);
  if (!target.has_filename() || target.filename() == io::kManifestJson) {
    throw InputError("--out " + target.string() +
                     ": give a file name for the calibration, e.g. DIR/calibration.json");
  }
  // The lock comes first: when the calibration goes into DIR, no other run may change the
  // recording while it is read.
  io::OutputFolder out(target.has_parent_path() ? target.parent_path() : fs::path("."), "calibrate",
                       {options.out ? "--out" : "DIR", {}});
  io::require_complete_folder(dir, "DIR");
  io::InputMapping mapping = options.mapping;
  if (options.mapping_file)
    mapping = io::merge_mappings(io::read_mapping_file(*options.mapping_file), mapping);
  const pipeline::LoadedInputs li = pipeline::load_calibration_inputs(dir, mapping);
  std::string note;
  if (options.camera) {
    require_camera_files(dir);
    note = check_frames_match_recording(dir);
  }
  const calib::CalibrationResult result = calibrate_inputs(li, options.method);
  add_file_inputs(out, li.files_read);
  if (options.mapping_file) add_file_inputs(out, {*options.mapping_file});
  if (options.camera) add_file_inputs(out, {dir / io::kCameraJson, dir / io::kFramesCsv});
  json j =
      write_calibration(dir, out.staging() / target.filename(), li, result, options, write_figures);
  out.publish();
  if (!note.empty()) fmt::print(stderr, "gyrorig: {}\n", note);
  return j;
}

}  // namespace gyrorig::app
