#include "calibrate_stage.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "camera_stage.hpp"
#include "commands.hpp"
#include "figures_calib.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/calibration_json.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "gyrorig/io/output_unit.hpp"
#include "gyrorig/pipeline/rate_table.hpp"
#include "gyrorig/pipeline/rate_table_logs.hpp"
#include "progress.hpp"
#include "publish.hpp"
#include "rate_table_stage.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Said when the logger's clock is off beyond the tolerance the budget would have assumed.
std::string clock_note(const calib::LoggerClock& c, double tolerance_ppm) {
  if (std::abs(c.rate_error_ppm()) <= tolerance_ppm) return "";
  return fmt::format(
      "note: the logger's clock runs {:+.1f} ppm (+-{:.1f}) against the camera's, beyond "
      "+-{:.1f} ppm (--clock-tolerance-ppm); every time was put on the camera's clock before "
      "calibrating",
      c.rate_error_ppm(), c.rate_std * 1e6, tolerance_ppm);
}

// Said when the swing leaves the static table's angles: the pot's fit is extrapolated there.
std::string extrapolation_note(const calib::CalibrationResult& r) {
  const auto b = calib::swing_beyond_table(r);
  if (!b) return "";
  return fmt::format(
      "note: the swing reaches {:.1f} ... {:.1f} deg, beyond the static table's {:.1f} ... {:.1f} "
      "deg: the pot's fit is extrapolated there and no line of the uncertainty budget carries "
      "that; set the table's angles to cover the release angle",
      b->swing_min_deg, b->swing_max_deg, b->table_min_deg, b->table_max_deg);
}

}  // namespace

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
                       bool write_figures, const CameraEvidence* camera) {
  json j = io::calibration_json(li.sources, result, options.method);
  if (camera) {
    j["logger_clock"] = logger_clock_json(camera->clock);
    for (const auto& c : calibrate_against_camera(dir, camera->track, li, result)) {
      json cam = io::estimate_json(c.scale.kc_V_per_dps);
      cam.update(camera_json(c.scale));
      io::rename_into_unit(cam, li.sources.output_unit);
      j["gyros"][c.gyro][io::key_in_unit("scale_V_per_dps", li.sources.output_unit)]["camera"] =
          cam;
    }
  }
  j["figures"] = json::array();
  if (write_figures) {
    Progress progress("figures");
    const auto files = write_calibration_figures(
        out.parent_path().empty() ? fs::path(".") : out.parent_path(), li.input, result,
        [&](double f) { progress.update(f); }, li.sources.output_unit);
    progress.done();
    for (const auto& f : files) j["figures"].push_back(f.filename().string());
  }
  io::write_file_atomic(out, j.dump(2) + "\n");
  return j;
}

// The mapping's rate_table: a real table's logs, one file per commanded rate or move.
json calibrate_rate_table_logs(const io::InputMapping& mapping,
                               const std::optional<fs::path>& mapping_file, io::OutputFolder& out,
                               const fs::path& target) {
  const pipeline::RateTableLogInputs logs = pipeline::load_rate_table_logs(mapping);
  const std::vector<pipeline::RateTableGyro> gyros =
      pipeline::calibrate_rate_table_logs(logs, *mapping.rate_table);
  add_file_inputs(out, logs.files_read);
  if (mapping_file) add_file_inputs(out, {*mapping_file});
  const std::string mapping_name = mapping_file ? mapping_file->filename().string() : "";
  const json j = rate_table_calibration_json(logs.sources, mapping_name, gyros, logs.output_unit);
  io::write_file_atomic(out.staging() / target.filename(), j.dump(2) + "\n");
  out.publish();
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
  if (mapping.rate_table) {
    if (options.camera) throw InputError("--camera: a rate table's logs have no frames");
    return calibrate_rate_table_logs(mapping, options.mapping_file, out, target);
  }
  pipeline::LoadedInputs li = pipeline::load_calibration_inputs(dir, mapping);
  if (const auto profile = pipeline::load_rate_table_profile(dir)) {
    if (options.camera) throw InputError("--camera: a rate table's recording has no frames");
    std::vector<pipeline::RateTableGyro> gyros;
    try {
      gyros = pipeline::calibrate_rate_table(li.input, *profile);
    } catch (const core::InputError& e) {
      throw InputError(li.recording_where + ": " + e.what());
    }
    add_file_inputs(out, li.files_read);
    add_file_inputs(out, profile->files);
    const json j =
        rate_table_calibration_json(li.sources, profile->files.front().filename().string(), gyros);
    io::write_file_atomic(out.staging() / target.filename(), j.dump(2) + "\n");
    out.publish();
    return j;
  }
  std::vector<std::string> notes;
  std::optional<CameraEvidence> camera;
  if (options.camera) {
    require_camera_files(dir);
    notes.push_back(check_frames_match_recording(dir));
    camera = camera_evidence(dir, li);
    // Every rate the calibration sees is then true to the camera's clock, whatever the
    // logger's crystal did (issue 20, item 8).
    li.input = calib::on_outside_clock(li.input, camera->clock);
    notes.push_back(clock_note(camera->clock, options.method.clock_tolerance_ppm));
  }
  const calib::CalibrationResult result = calibrate_inputs(li, options.method);
  notes.push_back(extrapolation_note(result));
  add_file_inputs(out, li.files_read);
  if (options.mapping_file) add_file_inputs(out, {*options.mapping_file});
  if (options.camera) add_file_inputs(out, {dir / io::kCameraJson, dir / io::kFramesCsv});
  json j = write_calibration(dir, out.staging() / target.filename(), li, result, options,
                             write_figures, camera ? &*camera : nullptr);
  out.publish();
  for (const std::string& note : notes) {
    if (!note.empty()) fmt::print(stderr, "gyrorig: {}\n", note);
  }
  return j;
}

}  // namespace gyrorig::app
