#include <fmt/core.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calibrate_stage.hpp"
#include "commands.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "rate_table_stage.hpp"

namespace gyrorig::app {

namespace {

// What CLI11 parsed. Options with a field of their own in CalibrateOptions are parsed straight
// into `options`; the others need a step CLI11 cannot take (splitting NAME=COLUMN, or telling
// an option left out from an empty one), done by options_from_args.
struct CalibrateArgs {
  std::string dir;
  CalibrateOptions options;
  std::string recording, metadata, pot_static, mapping, out;
  std::optional<std::string> time_column;
  std::vector<std::string> gyros, rests;
  bool no_metadata = false, no_figures = false, no_delay = false, quiet = false;
  std::optional<double> release;
};

// --gyro NAME=COLUMN. The gyro's datasheet values stay unset, for recording.json or the
// mapping file to give.
io::GyroColumn gyro_from_arg(const std::string& g) {
  const auto eq = g.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == g.size()) {
    throw InputError("--gyro " + core::excerpt(g) + ": give NAME=COLUMN, e.g. idg300_gyro_y=ch2");
  }
  return {g.substr(0, eq), g.substr(eq + 1), {}, {}, {}, {}, {}};
}

// Only the options given are set: the mapping file and recording.json supply the rest
// (merge_mappings), so an option left out must stay unset here.
io::InputMapping mapping_from_args(const CalibrateArgs& a) {
  io::InputMapping mm = a.options.mapping;
  if (!a.recording.empty()) mm.recording_csv = a.recording;
  if (!a.metadata.empty()) mm.recording_json = a.metadata;
  mm.no_recording_json = a.no_metadata;
  if (!a.pot_static.empty()) mm.pot_static_csv = a.pot_static;
  if (a.time_column) mm.time_column = *a.time_column;
  for (const auto& g : a.gyros) mm.gyros.push_back(gyro_from_arg(g));
  if (!a.rests.empty()) {
    std::vector<calib::TimeWindow> w;
    for (const auto& r : a.rests) w.push_back(io::parse_time_window(r));
    mm.rest_periods = w;
  }
  if (a.release) mm.release_t_s = a.release;
  return mm;
}

CalibrateOptions options_from_args(const CalibrateArgs& a) {
  CalibrateOptions options = a.options;
  // Each edge has its domain (domain_validator); their order is a fact of the two options,
  // not of the recording that calib's own check would name.
  if (!(options.method.cutoff_Hz < options.method.stop_Hz)) {
    throw InputError("--cutoff-Hz " + core::format_number(options.method.cutoff_Hz) +
                     " must be below --stop-Hz " + core::format_number(options.method.stop_Hz) +
                     " (the ZPLP's pass band ends where its transition band starts)");
  }
  options.mapping = mapping_from_args(a);
  if (!a.mapping.empty()) options.mapping_file = a.mapping;
  options.method.compensate_delay = !a.no_delay;
  if (!a.out.empty()) options.out = a.out;
  return options;
}

// Where the recording is: the files, or a mapping file describing them.
void add_input_options(CLI::App* cmd, CalibrateArgs* a) {
  auto* g_in = "Inputs (defaults: the files gyrorig simulate writes)";
  cmd->add_option("--recording", a->recording, "Logger CSV (default DIR/recording.csv)")
      ->group(g_in);
  cmd->add_option("--metadata", a->metadata,
                  "recording.json (default DIR/recording.json if present)")
      ->group(g_in);
  cmd->add_flag("--no-metadata", a->no_metadata, "Ignore DIR/recording.json")->group(g_in);
  cmd->add_option("--pot-static", a->pot_static, "Static pot table (default DIR/pot_static.csv)")
      ->group(g_in);
  cmd->add_option("--mapping", a->mapping,
                  "JSON file describing a logger's file (docs/calibrate.md), or a rate table's "
                  "logs, one file a step (its rate_table block: docs/campaigns.md)")
      ->check(CLI::ExistingFile)
      ->group(g_in);
}

// How a logger's file is laid out, and its datasheet: each number checked for its
// domain (io/input_domains.hpp), as its mapping-file key is.
void add_layout_options(CLI::App* cmd, CalibrateArgs* a) {
  auto& m = a->options.mapping;
  auto* g_map = "Logger layout (override recording.json and the mapping file)";
  cmd->add_option("--time-column", a->time_column,
                  "Time column by name or position (#1; default t_s; '' for none)")
      ->group(g_map);
  cmd->add_option("--time-unit", m.time_unit,
                  "Unit of the time column: s, ms, us, or ticks (of --tick-s)")
      ->check(CLI::IsMember(io::kTimeUnits))
      ->group(g_map);
  cmd->add_option("--tick-s", m.tick_s, "One tick of a time column counted in ticks, in s")
      ->check(domain_validator(io::domain::kTickS))
      ->group(g_map);
  cmd->add_option("--delimiter", m.delimiter,
                  "Fields split at commas (comma, default) or at spaces and tabs (whitespace)")
      ->check(CLI::IsMember(io::kDelimiters))
      ->group(g_map);
  cmd->add_flag_callback(
         "--no-header", [&m] { m.header = false; },
         "The file has no header line: give every column by position, #1 the first")
      ->group(g_map);
  cmd->add_option("--sample-rate-Hz", m.sample_rate_Hz,
                  "Logger rate, for a file without time column")
      ->check(domain_validator(io::domain::kSampleRateHz))
      ->group(g_map);
  cmd->add_option("--pot-column", m.pot_column, "Potentiometer column (default pot_V)")
      ->group(g_map);
  cmd->add_option("--gyro", a->gyros, "Gyro axis to calibrate, NAME=COLUMN (repeatable)")
      ->group(g_map);
  cmd->add_option(
         "--units", m.units,
         "Values in the file: V (default), counts, or dps (a digital gyro's own deg/s; on a "
         "pendulum, with --pot-units for the pot)")
      ->check(CLI::IsMember(io::kValueUnits))
      ->group(g_map);
  cmd->add_option("--pot-units", m.pot_units,
                  "With --units dps: the pot's values, V or counts (through the ADC)")
      ->check(CLI::IsMember(io::kPotUnits))
      ->group(g_map);
  cmd->add_option("--gyro-lsb-dps", m.gyro_lsb_dps,
                  "With --units dps: the digital gyro's output step in deg/s (its datasheet's "
                  "sensitivity), for the uncertainty budget")
      ->check(domain_validator(io::domain::kGyroLsbDps))
      ->group(g_map);
  cmd->add_option("--adc-bits", m.adc_bits,
                  "ADC resolution, for counts: V = counts * vref / 2^bits")
      ->check(domain_validator(io::domain::kAdcBits))
      ->group(g_map);
  cmd->add_option("--adc-vref-V", m.adc_vref_V, "ADC reference voltage, for counts")
      ->check(domain_validator(io::domain::kVrefV))
      ->group(g_map);
  cmd->add_option("--rest", a->rests, "Rest period START:END in s (repeatable)")->group(g_map);
  cmd->add_option("--release-s", a->release,
                  "Release time (default: recording.json, else estimated)")
      ->check(domain_validator(io::domain::kTimeS))
      ->group(g_map);
  cmd->add_option("--pot-slope-V-per-deg", m.pot_slope_V_per_deg,
                  "Pot slope, instead of pot_static.csv")
      ->check(domain_validator(io::domain::kPotSlopeVPerDeg))
      ->group(g_map);
  cmd->add_option("--pot-offset-V", m.pot_offset_V, "Pot offset, with --pot-slope-V-per-deg")
      ->check(domain_validator(io::domain::kLoggerVoltageV))
      ->group(g_map);
  cmd->add_option("--part", m.part, "Datasheet part name, for gyros without metadata")
      ->group(g_map);
  cmd->add_option("--nominal-scale-V-per-dps", m.nominal_scale_V_per_dps,
                  "Datasheet scale factor, for gyros without metadata")
      ->check(domain_validator(io::domain::kNominalScaleVPerDps))
      ->group(g_map);
  cmd->add_option("--scale-tolerance-pct", m.scale_tolerance_pct,
                  "Datasheet tolerance of the scale (%)")
      ->check(domain_validator(io::domain::kScaleTolerancePct))
      ->group(g_map);
  cmd->add_option("--nominal-zero-rate-V", m.nominal_zero_rate_V, "Datasheet zero-rate output (V)")
      ->check(domain_validator(io::domain::kNominalZeroRateV))
      ->group(g_map);
}

// The method (calib::CalibrationOptions), each number in its domain.
void add_method_options(CLI::App* cmd, CalibrateArgs* a) {
  auto& o = a->options.method;
  auto* g_m = "Method";
  cmd->add_option("--cutoff-Hz", o.cutoff_Hz, "ZPLP pass-band edge")
      ->capture_default_str()
      ->check(domain_validator(io::domain::kFilterEdgeHz))
      ->group(g_m);
  cmd->add_option("--stop-Hz", o.stop_Hz, "ZPLP stop-band edge")
      ->capture_default_str()
      ->check(domain_validator(io::domain::kFilterEdgeHz))
      ->group(g_m);
  cmd->add_option("--attenuation-dB", o.attenuation_dB, "ZPLP stop-band attenuation")
      ->capture_default_str()
      ->check(domain_validator(io::domain::kAttenuationDb))
      ->group(g_m);
  cmd->add_option("--min-rate-dps", o.min_rate_dps,
                  "|omega| threshold for the pointwise Kc and the swing")
      ->capture_default_str()
      ->check(domain_validator(io::domain::kMinRateDps))
      ->group(g_m);
  cmd->add_option("--pot-order", o.pot_order,
                  "Pot fit order for the angle: 0 auto (a cubic with 6 or more angles), 1 the "
                  "paper's line, up to 5")
      ->capture_default_str()
      ->check(whole_number_validator(0, 5))
      ->group(g_m);
  cmd->add_option("--bootstrap", o.bootstrap_replicates, "Bootstrap replicates")
      ->capture_default_str()
      ->check(whole_number_validator(20, 100000))
      ->group(g_m);
  cmd->add_option("--seed", o.seed, "Seed of the bootstrap")
      ->capture_default_str()
      ->check(seed_validator())
      ->group(g_m);
  cmd->add_flag("--no-delay", a->no_delay, "Do not estimate and compensate the gyro delay")
      ->group(g_m);
  cmd->add_option("--max-delay-s", o.max_delay_s, "Largest gyro delay searched")
      ->capture_default_str()
      ->check(domain_validator(io::domain::kMaxDelayS))
      ->group(g_m);
  cmd->add_option("--clock-tolerance-ppm", o.clock_tolerance_ppm,
                  "The logger's clock rate within +- this, for the uncertainty budget "
                  "(assumed: a common crystal's 50 ppm); with --camera, the camera's clock")
      ->capture_default_str()
      ->check(domain_validator(io::domain::kClockTolerancePpm))
      ->group(g_m);
  cmd->add_flag("--zero-rate-scale,!--line-slope", o.zero_rate_scale,
                "Every Kc at zero rate, by a cubic fitted beside the line (the default: the "
                "datasheet's and the truth's scale); --line-slope: the line's slope over this "
                "swing instead, which holds the gyro's bend (narrower intervals)")
      ->group(g_m);
  cmd->add_flag("--camera", a->options.camera,
                "Also calibrate against the optical angle of DIR's frames (frames.csv, "
                "camera.json, frames/ from `gyrorig simulate --frames` or `gyrorig render`), "
                "after timing the logger's clock by the frames' times and putting every time "
                "on the camera's clock (calibration.json logger_clock)")
      ->group(g_m);
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Calibrate the gyros of a recording: the paper's method (pot regression, differentiated\n"
      "and ZPLP-filtered pendulum speed, ZB at rest, histogram mode of the pointwise Kc) and\n"
      "least squares, total least squares and the integrated form, each with a 95 % interval,\n"
      "and the anharmonic self-calibration from the gyro alone (no angle reference).\n"
      "A rate table's recording (DIR/rate_steps.csv or DIR/rate_turns.csv beside it) is\n"
      "calibrated the IEEE way instead: the mean output per step and the least-squares line\n"
      "over the rates, or the output's integral over whole turns (docs/campaigns.md).\n"
      "Reads DIR/recording.csv, DIR/recording.json and DIR/pot_static.csv (or a real logger's\n"
      "file described by the options or --mapping, see docs/calibrate.md), and\n"
      "DIR/accel_six_position.csv when recording.json names the accelerometer as the static\n"
      "reference (pot_static_reference); writes\n"
      "DIR/calibration.json and the figures fig3_pot_static.png, fig4_<gyro>.png,\n"
      "fig5_<gyro>.png, and prints Table 1.");
  cmd->add_option("dir", a->dir, "Folder with the recording (and where the outputs go)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out,-o", a->out, "Calibration file (default DIR/calibration.json)")
      ->check(output_file_validator());
  add_input_options(cmd, a.get());
  add_layout_options(cmd, a.get());
  add_method_options(cmd, a.get());
  cmd->add_flag("--no-figures", a->no_figures, "Write calibration.json only");
  cmd->add_flag("--quiet,-q", a->quiet, "Do not print Table 1 and the uncertainty budget");
  cmd->callback([a] {
    const auto cal = calibrate_directory(a->dir, options_from_args(*a), !a->no_figures);
    if (a->quiet) return;
    if (cal.value("rig", "") == "rate_table") {
      fmt::print("{}", format_rate_table(cal));
    } else {
      const std::string refs = format_references_table(cal);
      fmt::print("{}\n{}{}", format_table1(cal), format_budget_table(cal),
                 refs.empty() ? "" : "\n" + refs);
    }
  });
}

}  // namespace gyrorig::app
