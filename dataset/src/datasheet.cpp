#include "datasheet.hpp"

#include "gyrorig/core/version.hpp"
#include "gyrorig/dataset/trial_record.hpp"
#include "gyrorig/dataset/trials.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/suite.hpp"
#include "gyrorig/sweep/number_text.hpp"

namespace gyrorig::dataset {

namespace {

using sweep::number_text;

std::string fields_section(const DatasetSpec& spec) {
  const scene::Scene base = scene::load_scene(spec.base);
  std::string s =
      "## Fields\n\nEvery dataset carries its unit in the attribute `unit` (the tables: in "
      "their column names, or a unit per row); per trial "
      "`/trials/<id>` (six digits) has the attributes `id`, `split`, `status`, `reason`.\n\n"
      "| field | unit | meaning |\n|---|---|---|\n";
  if (spec.include.recording) {
    s += "| `recording/t_s`, `recording/t_ns` | s, ns | the logger's time from the start of the "
         "recording, and as int64 nanoseconds, strictly increasing |\n";
    for (const auto& c : sensors::logged_channels(base.sensors)) {
      s +=
          "| `recording/" + c.name + "_V` | V | the logged sample of " + c.name + " (ADC grid) |\n";
    }
  }
  if (spec.include.truth) {
    s += "| `truth/t_s`, `truth/t_ns` | s, ns | the truth's time, and as int64 nanoseconds |\n";
    s += "| `truth/theta_deg`, `omega_dps`, `alpha_dps2` | deg, deg/s, deg/s^2 | the pin angle "
         "and its derivatives |\n";
    s += "| `truth/imu_w{x,y,z}_dps` | deg/s | the board's true angular rate in its frame |\n";
    s += "| `truth/imu_f{x,y,z}_m_s2` | m/s^2 | the board's true specific force |\n";
  }
  if (spec.include.frames) {
    s += "| `frames/rgb` | sRGB, 8 bits | the camera's frames, frames x height x width x 3 (" +
         std::to_string(spec.frames.count) + " at " + number_text(spec.frames.fps) +
         " fps from 0.5 s before release) |\n";
    s += "| `frames/t_s`, `t_ns`, `theta_deg`, `omega_dps` | s, ns, deg, deg/s | each frame's "
         "time and the true pendulum state then |\n";
    s += "| `frames/{arm,pivot}_marker_{x,y}_px` | px | the markers' true centres in the "
         "image |\n";
    s += "| `frames/camera_json` | json | the camera (intrinsics, pose, markers), as `gyrorig "
         "render` writes camera.json |\n";
  }
  s += "| `labels` | per row | a table of `path`, `unit`, `value`, one row per label: |\n";
  s += "| `as_built/...` | by name | every number of truth.json (the built rig, the as-built "
       "sensors, the logger) at its JSON path, a vector's elements as `.../0`, `.../1`, ... |\n";
  s += "| `drawn/<key>` | by name | the value drawn for the trial |\n";
  s += "| `calibration/<channel>/<method>/...` | V/(deg/s), % | the calibration the "
       "pipeline found, its error and 95 % interval against the truth |\n";
  s += "| `noise/<channel>/noise_density_dps_per_rtHz`, `rate_random_walk_dps_per_rts`, "
       "`bias_instability_dps` | deg/s/sqrt(Hz), (deg/s)/sqrt(s), deg/s | gyrorig's noise "
       "parameters |\n";
  s += "| `noise/<channel>/gyroscope_noise_density`, `gyroscope_random_walk` | "
       "rad/s/sqrt(Hz), rad/s^2/sqrt(Hz) | the same in Kalibr's imu.yaml units |\n";
  s += "| `truth_json` | json | truth.json's text, as `gyrorig simulate` writes it |\n";
  s += "| `/index` | by column | one row per trial: id, split, status, every drawn parameter, ";
  std::string keys;
  for (const auto& k : key_label_names(spec)) keys += (keys.empty() ? "" : ", ") + k;
  return s + keys + " |\n\n";
}

std::string made_section(const DatasetSpec& spec, const BuildSummary& summary,
                         const BuildOptions& options) {
  std::string s = "## How it was made\n\nEach trial `id` (0 ... " +
                  std::to_string(spec.trials - 1) + ") loads the base scene `" + spec.base_in_spec +
                  "` (relative to the spec's folder), sets the drawn parameters, simulates the "
                  "pendulum (Simbody), records the "
                  "sensors and the logger, and calibrates the recording, in memory (gyrorig " +
                  std::string(core::kVersion) +
                  "). Its draws and its sensor and calibration seeds derive from (seed " +
                  std::to_string(spec.seed) +
                  ", id) alone; its split from a hash of the id alone, so a larger dataset "
                  "keeps every trial's split. The truth trace is at " +
                  number_text(spec.truth_rate_Hz) + " Hz.\n\n";
  s += "| parameter | unit | distribution |\n|---|---|---|\n";
  for (const auto& p : spec.params) {
    s += "| `" + p.key + "` | " + unit_of_key(p.key) + " | " + describe(p.values) + " |\n";
  }
  if (spec.params.empty()) s += "| (none: only the seeds vary) | | |\n";
  s += "\n| split | fraction | trials |\n|---|---|---|\n";
  s += "| train | " + number_text(spec.split.train) + " | " + std::to_string(summary.per_split[0]) +
       " |\n";
  s += "| val | " + number_text(spec.split.val) + " | " + std::to_string(summary.per_split[1]) +
       " |\n";
  s += "| test | " + number_text(spec.split.test) + " | " + std::to_string(summary.per_split[2]) +
       " |\n\n";
  s += std::to_string(summary.trials) + " trials, " + std::to_string(summary.failed) +
       " failed (status `failed`, the reason in the trial's `reason`).\n\n";
  s += "Rebuild it exactly, in the spec's folder, into a new folder DIR (the same bytes, "
       "whatever the thread count, shards or MPI ranks, the working folder, and whether a run "
       "was resumed):\n\n```sh\n" +
       options.command + "\n```\n\n";
  return s;
}

}  // namespace

std::string describe(const sweep::Distribution& d) {
  switch (d.kind) {
    case sweep::DistributionKind::kUniform:
      return "uniform [" + number_text(d.a) + ", " + number_text(d.b) + ")";
    case sweep::DistributionKind::kLogUniform:
      return "log-uniform [" + number_text(d.a) + ", " + number_text(d.b) + ")";
    case sweep::DistributionKind::kNormal:
      return "normal (mean " + number_text(d.a) + ", sd " + number_text(d.b) + ")";
    default: {
      std::string v;
      for (const auto& x : d.values) v += (v.empty() ? "" : ", ") + x;
      return "one of, equally likely: " + v;
    }
  }
}

std::string datasheet_md(const DatasetSpec& spec, const BuildSummary& summary,
                         const BuildOptions& options) {
  std::string s = "# Datasheet: " + spec.name + "\n\n";
  s += "## Purpose\n\nSynthetic trials of a MEMS rate gyro calibrated on a compound pendulum "
       "(gyrorig), with exact labels: for training and testing estimators of the gyro's scale "
       "factor, zero bias and noise (calibration, bias tracking, learned denoisers).";
  if (!spec.description.empty()) s += " " + spec.description;
  s += "\n\n";
  s += made_section(spec, summary, options);
  s += fields_section(spec);
  s += "## Known limits\n\nThe sensor model (docs/sensors.md) leaves out: quantization noise "
       "beyond the ADC's grid, vibration and shock, electromagnetic interference, ageing and "
       "hysteresis, temperature other than a linear ramp, nonlinearity other than a cubic, "
       "and any mechanical compliance of the arm or the board mount. The physics is a rigid "
       "1-DOF pendulum (viscous and Coulomb friction at the pivot). Real labs' timing "
       "glitches (dropped samples) are not simulated. Labels are exact for the model, not for "
       "any real sensor.\n";
  return s;
}

}  // namespace gyrorig::dataset
