#include "gyrorig/validate/external.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "gyrorig/calib/method_scales.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/recording_files.hpp"

namespace gyrorig::validate {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void bad(const fs::path& file, const std::string& key, const std::string& why) {
  throw core::InputError(core::Where{file.string(), 0, key}, why);
}

double number_at(const json& j, const char* name, const fs::path& file, const std::string& key) {
  if (!j.contains(name) || !j[name].is_number()) bad(file, key + "." + name, "expected a number");
  const double v = j[name].get<double>();
  if (!std::isfinite(v)) bad(file, key + "." + name, "must be finite");
  return v;
}

// {"value": x, "ci95": [lo, hi]} with lo <= x <= hi.
calib::ScaleEstimate scale_at(const json& j, const fs::path& file, const std::string& key) {
  calib::ScaleEstimate e;
  if (!j.is_object()) bad(file, key, "expected {\"value\": ..., \"ci95\": [lo, hi]}");
  e.value = number_at(j, "value", file, key);
  if (!j.contains("ci95") || !j["ci95"].is_array() || j["ci95"].size() != 2 ||
      !j["ci95"][0].is_number() || !j["ci95"][1].is_number()) {
    bad(file, key + ".ci95", "expected [lo, hi], two numbers");
  }
  e.ci95_lo = j["ci95"][0].get<double>();
  e.ci95_hi = j["ci95"][1].get<double>();
  if (!(e.ci95_lo <= e.value && e.value <= e.ci95_hi)) {
    bad(file, key + ".ci95", "must hold the value: lo <= value <= hi");
  }
  return e;
}

// A result the calibrator reports absent with its reason: left out like a missing one.
bool absent(const json& e) {
  return e.is_object() && e.contains("value") && e["value"].is_null() &&
         e.contains("absent_reason") && e["absent_reason"].is_string();
}

// `key`.scale_V_per_dps's methods into c (each left out stays NaN); refused when it holds none.
void read_methods(const json& g, const fs::path& file, const std::string& key,
                  calib::GyroCalibration& c) {
  if (!g.is_object()) bad(file, key, "expected an object");
  if (!g.contains("scale_V_per_dps") || !g["scale_V_per_dps"].is_object()) {
    bad(file, key + ".scale_V_per_dps", "required: an object of methods");
  }
  const json& s = g["scale_V_per_dps"];
  // A method left out stays NaN: its criteria fail as "no value", the others are judged.
  bool any = false;
  for (const auto& [m, e] : calib::method_scales(c)) {
    if (!s.contains(m) || absent(s[m])) continue;
    *e = scale_at(s[m], file, key + ".scale_V_per_dps." + m);
    any = true;
  }
  if (!any) bad(file, key + ".scale_V_per_dps", "holds none of the methods");
}

calib::GyroCalibration gyro_at(const std::string& name, const json& g, const fs::path& file) {
  const std::string key = "gyros." + name;
  calib::GyroCalibration c;
  c.name = name;
  read_methods(g, file, key, c);
  if (!g.contains("zero_bias_V") || !g["zero_bias_V"].is_object()) {
    bad(file, key + ".zero_bias_V", "required: {\"value\": ...}");
  }
  c.zero_bias_V.value = number_at(g["zero_bias_V"], "value", file, key + ".zero_bias_V");
  const auto word = [&](const char* k) {
    if (!g.contains(k) || !g[k].is_string()) bad(file, key + "." + k, "required: a word");
    return g[k].get<std::string>();
  };
  const auto polarity = core::parse_polarity(word("polarity"));
  if (!polarity) bad(file, key + ".polarity", "expected normal, inverted or unknown");
  const auto verdict = core::parse_verdict(word("verdict"));
  if (!verdict) bad(file, key + ".verdict", "expected in_spec, out_of_spec, inconclusive, ...");
  c.verdict.polarity = *polarity;
  c.verdict.verdict = *verdict;
  return c;
}

// The calibrator's Kc against the encoder (gyros.<name>.encoder.scale_V_per_dps) and over every
// reference at once (gyros.<name>.all_references.kc_V_per_dps), where it reports them: read
// as strictly as the pot's, so a suite's encoder.* and all_references.* criteria judge it.
void read_other_references(const json& gyros, const fs::path& file, calib::CalibrationResult& r) {
  bool any_encoder = false, any_combined = false;
  for (const auto& [name, g] : gyros.items()) {
    any_encoder = any_encoder || g.contains("encoder");
    any_combined = any_combined || g.contains("all_references");
  }
  if (any_encoder) r.encoder.emplace();
  for (std::size_t i = 0; i < r.gyros.size(); ++i) {
    const std::string key = "gyros." + r.gyros[i].name;
    const json& g = gyros[r.gyros[i].name];
    if (any_encoder) {
      calib::GyroCalibration e;  // a gyro without the block: its criteria read "no value"
      e.name = r.gyros[i].name;
      if (g.contains("encoder")) read_methods(g["encoder"], file, key + ".encoder", e);
      r.encoder->gyros.push_back(e);
    }
    if (!any_combined) continue;
    calib::CombinedScale c;
    c.absent_reason = "not reported";
    const json* a = g.contains("all_references") ? &g["all_references"] : nullptr;
    if (a && a->is_object() && a->contains("absent_reason") && !a->contains("kc_V_per_dps")) {
      if (!(*a)["absent_reason"].is_string())
        bad(file, key + ".all_references.absent_reason", "expected a string");
      c.absent_reason = (*a)["absent_reason"].get<std::string>();
    } else if (a) {
      if (!a->is_object()) bad(file, key + ".all_references", "expected an object");
      c.kc_V_per_dps =
          scale_at(a->value("kc_V_per_dps", json()), file, key + ".all_references.kc_V_per_dps");
      c.absent_reason.clear();
    }
    r.combined.push_back(c);
  }
}

}  // namespace

calib::CalibrationResult read_external_calibration(const fs::path& file) {
  if (!fs::exists(file)) bad(file, "", "the calibrator wrote no calibration.json");
  const std::string text =
      core::read_input_file(file, core::kMaxSmallFileBytes, "the calibrator's output");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    bad(file, "", std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) bad(file, "", "expected a JSON object");
  if (j.value("format", "") != io::kCalibrationFormat) {
    bad(file, "format", std::string("expected \"") + io::kCalibrationFormat + "\"");
  }
  if (!j.contains("gyros") || !j["gyros"].is_object() || j["gyros"].empty()) {
    bad(file, "gyros", "required: an object with one entry per calibrated gyro");
  }
  calib::CalibrationResult r;
  for (const auto& [name, g] : j["gyros"].items()) r.gyros.push_back(gyro_at(name, g, file));
  read_other_references(j["gyros"], file, r);
  return r;
}

namespace {

// Why a finished command gave no usable calibration ("" when it exited with status 0).
std::string process_problem(const ProcessResult& p, double timeout_s) {
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", timeout_s);
  if (p.timed_out) return std::string("the calibrator ran over its ") + limit + " s limit";
  if (p.signal != 0) return "the calibrator was killed by signal " + std::to_string(p.signal);
  // The shell reports a command that died of signal N as exit status 128 + N.
  if (p.exit_status > 128) {
    return "the calibrator died of signal " + std::to_string(p.exit_status - 128) +
           " (exit status " + std::to_string(p.exit_status) + ")";
  }
  if (p.exit_status != 0)
    return "the calibrator exited with status " + std::to_string(p.exit_status);
  return {};
}

// The last non-empty line of the command's output, for a one-line reason.
std::string last_line(const std::string& text) {
  const std::size_t end = text.find_last_not_of("\r\n ");
  if (end == std::string::npos) return {};
  const std::size_t nl = text.rfind('\n', end);
  const std::size_t begin = nl == std::string::npos ? 0 : nl + 1;
  return core::cut(text.substr(begin, end + 1 - begin));
}

// What a lab's logger has, and nothing of the truth.
void write_lab_folder(const fs::path& dir, const pipeline::TrialResult& trial) {
  io::ensure_directory(dir);
  io::write_file_atomic(dir / io::kRecordingCsv, io::recording_csv(trial.sensors.recording));
  io::write_file_atomic(dir / io::kRecordingJson,
                        io::recording_json(trial.scene, trial.sensors.recording).dump(2) + "\n");
  io::write_file_atomic(dir / io::kPotStaticCsv, io::pot_static_csv(trial.sensors.pot_static));
}

sweep::CaseResult failed(const sweep::CaseId& id, const std::string& reason) {
  sweep::CaseResult r;
  r.id = id;
  r.status = core::TrialStatus::kFailed;
  r.reason = reason;
  return r;
}

}  // namespace

sweep::CaseResult run_external_case(const sweep::SweepPlan& plan, std::size_t index,
                                    const ExternalCalibrator& calibrator, std::string& log) {
  const sweep::CaseSetup setup = plan.setup(index);
  pipeline::TrialResult trial;
  try {
    pipeline::TrialOptions o;
    o.calibrate = false;  // the calibrator's job
    o.sensor_seed = setup.seeds.sensors;
    trial = pipeline::run_trial(plan.scene(setup), o);
  } catch (const std::exception& e) {
    return failed(setup.id, e.what());
  }
  const fs::path dir = calibrator.work / ("seed_" + std::to_string(setup.id.seed));
  write_lab_folder(dir, trial);
  const ProcessResult p = run_with_timeout(command_for(calibrator.command, dir),
                                           calibrator.timeout_s, dir / "stderr.txt");
  log = p.stderr_text;
  if (const std::string why = process_problem(p, calibrator.timeout_s); !why.empty()) {
    const std::string said = last_line(p.stderr_text);
    return failed(setup.id, why + (said.empty() ? "" : ": " + said));
  }
  try {
    const calib::CalibrationResult c = read_external_calibration(dir / io::kCalibrationJson);
    trial.comparison = pipeline::compare_with_truth(trial.sensors.gyro_truth, c);
  } catch (const std::exception& e) {
    // A malformed file, or a gyro the recording does not have (no truth to compare with);
    // named as the command saw its folder, not by this run's temporary path.
    std::string why = e.what();
    const std::string where = dir.string();
    for (auto at = why.find(where); at != std::string::npos; at = why.find(where)) {
      why.replace(at, where.size(), "{dir}");
    }
    return failed(setup.id, why);
  }
  return sweep::case_result(setup.id, trial);
}

}  // namespace gyrorig::validate
