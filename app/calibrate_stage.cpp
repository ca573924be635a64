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

namespace {

double get(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return std::nan("");
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : std::nan("");
}

std::string mv(double v, int decimals = 4) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v * 1e3, decimals) : "-";
}

std::string cell_estimate(const json& e) {
  const double v = get(e, {"value"});
  if (!std::isfinite(v)) return "-";
  const json& ci = e["ci95"];
  const double lo = ci[0].is_number() ? ci[0].get<double>() : std::nan("");
  const double hi = ci[1].is_number() ? ci[1].get<double>() : std::nan("");
  return fmt::format("{} [{}, {}]", mv(v), mv(lo), mv(hi));
}

}  // namespace

std::string format_table1(const json& cal) {
  std::vector<std::string> names;
  for (const auto& [name, g] : cal.at("gyros").items()) names.push_back(name);
  std::vector<std::vector<std::string>> rows;
  auto row = [&](const std::string& label, auto cell) {
    std::vector<std::string> r{label};
    for (const auto& n : names) r.push_back(cell(cal["gyros"][n]));
    rows.push_back(r);
  };
  row("gyro", [](const json& g) { return g.value("column", std::string()); });
  row("part", [](const json& g) { return g["specification"].value("part", std::string()); });
  row("specification", [](const json& g) {
    const double nom = get(g, {"specification", "nominal_scale_V_per_dps"});
    const double tol = get(g, {"specification", "scale_tolerance_pct"});
    if (!std::isfinite(nom)) return std::string("-");
    return std::isfinite(tol) ? fmt::format("{} +- {:g} %", mv(nom), tol) : mv(nom);
  });
  const std::pair<const char*, const char*> methods[] = {
      {"histogram_mode", "histogram mode (paper)"},   {"least_squares", "least squares"},
      {"total_least_squares", "total least squares"}, {"integrated", "integrated"},
      {"anharmonic", "anharmonic (no reference)"},    {"camera", "camera (optical angle)"}};
  for (const auto& [key, label] : methods) {
    const bool any = std::any_of(names.begin(), names.end(), [&, key = key](const auto& n) {
      return cal["gyros"][n]["scale_V_per_dps"].contains(key);
    });
    if (!any) continue;  // the camera row only with --camera
    row(label, [key = key](const json& g) {
      return g["scale_V_per_dps"].contains(key) ? cell_estimate(g["scale_V_per_dps"][key])
                                                : std::string("-");
    });
  }
  row("zero bias ZB, V", [](const json& g) {
    const double v = get(g, {"zero_bias_V", "value"}), se = get(g, {"zero_bias_V", "std_error"});
    const double nom = get(g, {"specification", "nominal_zero_rate_V"});
    std::string s = fmt::format("{:.5f} +- {:.3f} mV", v, 1.959964 * se * 1e3);
    if (std::isfinite(nom)) s += fmt::format(" (nom. {:.2f})", nom);
    return s;
  });
  row("gyro delay, ms",
      [](const json& g) { return fmt::format("{:.2f}", get(g, {"delay_s"}) * 1e3); });
  row("filter gain corr., %", [](const json& g) {
    return fmt::format("{:+.3f}", (get(g, {"output_filter", "gain_correction"}) - 1.0) * 100.0);
  });
  // The cubic's bend of the line, so a reader sees it whether or not it was corrected.
  row("bend (cubic), % of Kc", [](const json& g) {
    const bool applied = g.contains("nonlinearity") && g["nonlinearity"].value("applied", false);
    return fmt::format("{:+.3f} (t {:.1f}){}", get(g, {"nonlinearity", "line_slope_shift_pct"}),
                       get(g, {"nonlinearity", "cubic_t_value"}), applied ? ", corrected" : "");
  });
  row("polarity", [](const json& g) { return g.value("polarity", std::string()); });
  row("verdict", [](const json& g) {
    std::string v = g.value("verdict", std::string());
    for (auto& c : v) c = c == '_' ? ' ' : c;
    const double dev = get(g, {"verdict_detail", "scale_deviation_pct"});
    if (std::isfinite(dev)) v += fmt::format(" ({:+.1f} %)", dev);
    return v;
  });

  std::vector<std::size_t> width(names.size() + 1, 0);
  width[0] = 24;
  for (std::size_t c = 0; c < names.size(); ++c) width[c + 1] = names[c].size();
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  std::string out = "Table 1: scale factor Kc in mV/(deg/s) with 95 % intervals (cf. Tee et al.)\n";
  std::string header = fmt::format("{:<{}}", "", width[0]);
  for (std::size_t c = 0; c < names.size(); ++c)
    header += fmt::format("  {:<{}}", names[c], width[c + 1]);
  out += header + "\n";
  for (const auto& r : rows) {
    std::string line = fmt::format("{:<{}}", r[0], width[0]);
    for (std::size_t c = 1; c < r.size(); ++c) line += fmt::format("  {:<{}}", r[c], width[c]);
    out += line + "\n";
  }
  return out;
}

}  // namespace gyrorig::app
