#include "gyrorig/pipeline/calibration_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "encoder_counts.hpp"
#include "gyrorig/calib/pot_static.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/fields.hpp"
#include "gyrorig/core/file_name.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/io/csv.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/tilt_files.hpp"
#include "input_units.hpp"
#include "tilt_inputs.hpp"
#include "time_checks.hpp"

namespace gyrorig::pipeline {

using core::InputError;
using detail::Adc;
using detail::adc_of;
using detail::datasheet_of;
using detail::time_scale;
namespace fs = std::filesystem;

namespace {

const Eigen::VectorXd& column(const LabRecording& lab, const std::string& name) {
  const auto it = lab.columns.find(name);
  if (it == lab.columns.end()) {
    std::string names;
    for (const auto& h : lab.header) names += (names.empty() ? "" : ", ") + h;
    throw InputError(lab.csv_where + ": no column " + core::excerpt(name) +
                     " (the header has: " + core::excerpt(names) + ")");
  }
  return it->second;
}

// A column of volts as a logger reads them: finite, within ±100 V, not clipped by the ADC.
void check_signal(const LabRecording& lab, const Eigen::VectorXd& v, const std::string& column,
                  const Adc& adc) {
  check_voltages(lab.csv_where, lab.line, v, column);
  check_not_clipped(lab.csv_where, lab.line, v, column, adc.clip_low_V, adc.clip_high_V);
}

void read_signals(const LabRecording& lab, const ColumnPlan& plan, const io::InputMapping& m,
                  const Adc& adc, LoadedInputs& out) {
  auto& in = out.input;
  const io::RecordingMeta meta = lab.meta.value_or(io::RecordingMeta{});
  const auto rows = static_cast<Eigen::Index>(lab.line.size());
  out.sources.rows = static_cast<long>(rows);
  if (meta.samples && *meta.samples != static_cast<long>(rows)) {
    throw InputError(lab.meta_name.value_or("recording.json") +
                     ": samples: " + std::to_string(*meta.samples) + ", but " + lab.csv_where +
                     " has " + std::to_string(rows) +
                     " rows of data; the two files are not of one recording (or one was cut)");
  }
  if (!plan.time_column.empty()) {
    in.t_s = column(lab, plan.time_column) * time_scale(m);
    check_time(lab.csv_where, lab.line, in.t_s, plan.time_column);
    check_time_unit(lab.csv_where, in.t_s, plan.time_column, m.time_unit.value_or("s"));
  } else {
    const std::optional<double> rate = m.sample_rate_Hz ? m.sample_rate_Hz : meta.sample_rate_Hz;
    if (!rate || !(*rate > 0.0)) {
      throw InputError("no time column: give the logger's rate with --sample-rate-Hz");
    }
    in.t_s = Eigen::VectorXd::LinSpaced(rows, 0.0, static_cast<double>(rows - 1)) / *rate;
    if (rows < 3) throw InputError(lab.csv_where + ": fewer than 3 rows of data");
  }
  in.pot_V = column(lab, plan.pot_column) * adc.to_V;
  check_signal(lab, in.pot_V, plan.pot_column, adc);
  check_not_constant(lab.csv_where, in.pot_V, plan.pot_column,
                     "the pendulum never moved, or this is not the potentiometer's column");
  for (const auto& g : plan.gyros) {
    // A gyro's name names its figure files (fig4_<name>.png) and its calibration.json key.
    if (const std::string why = core::plain_file_name_problem(g.name); !why.empty()) {
      throw InputError("gyro name '" + g.name + "' " + why);
    }
    calib::GyroSignal s;
    s.name = g.name;
    if (adc.gyro_units == "dps") {
      s.V = column(lab, g.column);
      check_digital_rates(lab.csv_where, lab.line, s.V, g.column);
    } else {
      s.V = column(lab, g.column) * adc.to_V;
      check_signal(lab, s.V, g.column, adc);
    }
    check_not_constant(lab.csv_where, s.V, g.column,
                       "is the gyro connected, and is this its column?");
    s.datasheet = datasheet_of(g, meta, m);
    for (const auto& c : meta.channels) {
      if (c.column == g.column && c.pivot_axis_sign) s.pivot_axis_sign = *c.pivot_axis_sign;
    }
    in.gyros.push_back(std::move(s));
    out.sources.gyro_columns.push_back(g.column);
  }
  if (plan.encoder) {
    const EncoderPlan& e = *plan.encoder;
    const Eigen::VectorXd none;
    in.encoder =
        encoder_counts(lab.csv_where, lab.line, e, column(lab, e.column),
                       e.overspeed_column.empty() ? none : column(lab, e.overspeed_column), in.t_s);
    out.sources.encoder_column = e.column;
  }
}

// When the pendulum was still, and when it was let go.
void read_timing(const LabRecording& lab, const io::InputMapping& m, LoadedInputs& out) {
  auto& in = out.input;
  const io::RecordingMeta meta = lab.meta.value_or(io::RecordingMeta{});
  if (m.rest_periods) {
    in.rest_periods = *m.rest_periods;
  } else if (meta.rest_periods) {
    in.rest_periods = *meta.rest_periods;
  }
  if (in.rest_periods.empty()) {
    throw InputError(
        std::string("no rest period: ") +
        (lab.meta_name ? *lab.meta_name + " lists none" : "there is no recording.json") +
        "; say when the pendulum was still with --rest START:END (seconds), e.g. "
        "--rest 0:4.9");
  }
  for (std::size_t i = 0; i < in.rest_periods.size(); ++i) {
    const auto& w = in.rest_periods[i];
    check_rest_period(w, in.t_s, lab.csv_name);
    // Overlapping periods would count their common samples twice in ZB.
    for (std::size_t j = 0; j < i; ++j) {
      const auto& v = in.rest_periods[j];
      if (w.start_s <= v.end_s && v.start_s <= w.end_s) {
        throw InputError("rest periods " + core::format_number(v.start_s) + ":" +
                         core::format_number(v.end_s) + " and " + core::format_number(w.start_s) +
                         ":" + core::format_number(w.end_s) +
                         " s overlap; give each still stretch once");
      }
    }
  }
  in.release_t_s = m.release_t_s ? m.release_t_s : meta.release_t_s;
  if (in.release_t_s) {
    check_release(*in.release_t_s, in.t_s,
                  m.release_t_s ? "--release-s (or the mapping file's release_t_s)"
                                : lab.meta_name.value_or("recording.json") + ": release_t_s",
                  lab.csv_name);
  }
}

void read_pot_calibration(const LabRecording& lab, const io::InputMapping& m, LoadedInputs& out) {
  auto& in = out.input;
  if (m.pot_slope_V_per_deg || m.pot_offset_V) {
    if (!m.pot_slope_V_per_deg || !m.pot_offset_V) {
      throw InputError(
          "give both the pot's slope and offset (--pot-slope-V-per-deg and --pot-offset-V, or "
          "the mapping file's pot_calibration slope_V_per_deg and offset_V), or a "
          "pot_static.csv");
    }
    try {
      in.pot_given = calib::pot_fit_from_line(*m.pot_slope_V_per_deg, *m.pot_offset_V);
    } catch (const InputError& e) {
      throw InputError(std::string("--pot-slope-V-per-deg/--pot-offset-V: ") + e.what());
    }
    return;
  }
  if (!lab.pot_static) {
    throw InputError(lab.pot_static_where +
                     ": not found; give the static calibration with --pot-static "
                     "FILE, or --pot-slope-V-per-deg and --pot-offset-V");
  }
  out.sources.pot_static = lab.pot_static_name;
  in.pot_static = *lab.pot_static;
  std::optional<calib::SixPositionTable> six = lab.six_position;
  if (six)
    six->tau_samples = rest_correlation_times(six->columns, lab.columns, in.t_s, in.rest_periods);
  apply_static_reference(*in.pot_static, lab.meta ? &*lab.meta : nullptr,
                         lab.meta_name.value_or("recording.json"), six, lab.six_position_where);
  // The table's own faults (one angle, a flat voltage) named by its file here: calibrate's
  // messages name the recording.
  try {
    calib::fit_pot_static(*in.pot_static, 1);
  } catch (const InputError& e) {
    throw InputError(lab.pot_static_where + ": " + e.what());
  }
}

}  // namespace

namespace {

// calibration.json names the gyros, their columns and the input files: JSON is UTF-8, and a
// stray byte crashed its writer (exit status 1) after the calibration had run.
void check_utf8(const std::string& what, const std::string& text) {
  if (const std::string why = core::utf8_problem(text); !why.empty()) {
    throw InputError(what + " " + core::excerpt(text) + ": " + why +
                     "; it is written into calibration.json, which must be UTF-8");
  }
}

}  // namespace

namespace {

// recording.json's encoder channel, if it has one (two would be two angles of one pivot).
std::optional<EncoderPlan> encoder_plan(const io::RecordingMeta& meta,
                                        const std::optional<std::string>& meta_name) {
  std::optional<EncoderPlan> plan;
  for (std::size_t i = 0; i < meta.channels.size(); ++i) {
    const auto& c = meta.channels[i];
    if (c.kind != "encoder") continue;
    const std::string key =
        meta_name.value_or("recording.json") + " channels[" + std::to_string(i) + "]";
    if (plan) {
      throw InputError(key + ": a second encoder channel (" + plan->key + " is one); keep one");
    }
    check_utf8("encoder column", c.column);
    plan = EncoderPlan{c.column,          c.overspeed_column.value_or(""), key,
                       *c.counts_per_rev, c.max_count_frequency_Hz,        c.eccentricity_arcsec};
  }
  return plan;
}

}  // namespace

ColumnPlan plan_columns(const io::InputMapping& m, const io::RecordingMeta& meta,
                        const std::optional<std::string>& meta_name) {
  ColumnPlan plan;
  plan.time_column = m.time_column.value_or("t_s");
  plan.pot_column = m.pot_column.value_or("");
  if (plan.pot_column.empty()) {
    plan.pot_column = "pot_V";
    for (const auto& c : meta.channels) {
      if (c.kind == "potentiometer") plan.pot_column = c.column;
    }
  }
  plan.encoder = encoder_plan(meta, meta_name);
  plan.gyros = m.gyros;
  if (plan.gyros.empty()) {
    for (const auto& c : meta.channels) {
      if (c.kind == "gyro" && c.calibrate)
        plan.gyros.push_back({c.name, c.column, {}, {}, {}, {}, {}});
    }
  }
  for (std::size_t i = 0; i < plan.gyros.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (plan.gyros[i].name == plan.gyros[j].name) {
        throw InputError("gyro name '" + plan.gyros[i].name + "' is given twice (columns '" +
                         plan.gyros[j].column + "' and '" + plan.gyros[i].column +
                         "'); give each gyro its own name");
      }
    }
  }
  // A gyro read from the time or the pot column would be calibrated without a word.
  for (const auto& g : plan.gyros) {
    // Both are written into calibration.json, which must be UTF-8.
    check_utf8("gyro name", g.name);
    check_utf8("gyro column", g.column);
    if (g.column == plan.time_column || g.column == plan.pot_column) {
      throw InputError("gyro '" + g.name + "': column '" + g.column + "' is the " +
                       (g.column == plan.time_column ? "time" : "potentiometer") +
                       " column; give the gyro's own column with --gyro NAME=COLUMN");
    }
  }
  if (plan.gyros.empty()) {
    throw InputError(meta_name ? *meta_name +
                                     " marks no gyro channel with \"calibrate\": true; name the "
                                     "gyro axes to calibrate with --gyro NAME=COLUMN"
                               : "no gyro channel to calibrate: without recording.json, name "
                                 "them with --gyro NAME=COLUMN (or \"gyros\" in a mapping file)");
  }
  return plan;
}

namespace {

// The recording's columns calibrate reads: time, pot, gyros, the encoder's, and the
// accelerometer's when it is the static reference (its columns at rest give its noise's
// correlation, which the six faces' standard errors need: tilt_inputs.hpp).
std::vector<io::ColumnRequest> column_requests(const ColumnPlan& plan,
                                               const io::RecordingMeta& meta) {
  std::vector<io::ColumnRequest> req;
  if (!plan.time_column.empty()) {
    req.push_back({plan.time_column,
                   "name the time column with --time-column (or give --time-column '' "
                   "and --sample-rate-Hz for a file without one)"});
  }
  req.push_back({plan.pot_column, "name the potentiometer column with --pot-column"});
  for (const auto& g : plan.gyros)
    req.push_back({g.column, "name the gyro columns with --gyro NAME=COLUMN"});
  if (plan.encoder) {
    const std::string hint = "recording.json names it in its encoder channel";
    req.push_back({plan.encoder->column, hint, true});
    if (!plan.encoder->overspeed_column.empty()) {
      req.push_back({plan.encoder->overspeed_column, hint, true});
    }
  }
  if (meta.pot_static_reference && *meta.pot_static_reference != "protractor") {
    for (const auto& c : meta.channels) {
      if (c.kind == "accelerometer" && !c.column.empty())
        req.push_back({c.column,
                       "recording.json names it as an accelerometer channel; the "
                       "static reference measures its noise at rest"});
    }
  }
  return req;
}

}  // namespace

LoadedInputs calibration_inputs(const LabRecording& lab, const io::InputMapping& m) {
  LoadedInputs out;
  out.recording_where = lab.csv_where;
  out.sources.recording = lab.csv_name;
  out.sources.metadata = lab.meta_name;
  const io::RecordingMeta meta = lab.meta.value_or(io::RecordingMeta{});
  const ColumnPlan plan = plan_columns(m, meta, lab.meta_name);
  const Adc adc = adc_of(m, meta);
  out.sources.units = m.units.value_or("V");
  out.input.pot_lsb_V = out.input.gyro_lsb_V = adc.lsb_V;
  if (adc.gyro_units == "dps") {
    out.sources.pot_units = adc.units;
    out.sources.output_unit = "dps";
    out.input.gyro_lsb_V = adc.gyro_lsb_dps;  // calib's numbers are the gyro's own unit
  }
  read_signals(lab, plan, m, adc, out);
  read_timing(lab, m, out);
  read_pot_calibration(lab, m, out);
  return out;
}

LoadedInputs load_calibration_inputs(const fs::path& dir, const io::InputMapping& m) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder");
  const fs::path csv = m.recording_csv.value_or(dir / io::kRecordingCsv);
  if (!fs::exists(csv, ec)) {
    throw InputError(csv.string() +
                     ": not found; run gyrorig simulate --out DIR, or give the logger's file "
                     "with --recording FILE");
  }
  LabRecording lab;
  lab.csv_where = csv.string();
  lab.csv_name = csv.filename().string();
  check_utf8("file name", lab.csv_name);
  std::optional<fs::path> meta_file;
  if (!m.no_recording_json) {
    if (m.recording_json) {
      if (!fs::exists(*m.recording_json, ec)) {
        throw InputError(m.recording_json->string() + ": not found (given as the metadata file)");
      }
      meta_file = *m.recording_json;
    } else if (fs::exists(dir / io::kRecordingJson, ec)) {
      meta_file = dir / io::kRecordingJson;
    }
  }
  if (meta_file) {
    lab.meta = io::read_recording_json(*meta_file);
    lab.meta_name = meta_file->filename().string();
    check_utf8("file name", *lab.meta_name);
  }
  const io::RecordingMeta meta = lab.meta.value_or(io::RecordingMeta{});
  const ColumnPlan plan = plan_columns(m, meta, lab.meta_name);
  const Adc adc = adc_of(m, meta);
  const std::vector<io::ColumnRequest> req = column_requests(plan, meta);
  io::CsvLayout layout;
  layout.whitespace = m.delimiter.value_or("comma") == "whitespace";
  layout.header = m.header.value_or(true);
  io::CsvColumns table = io::read_csv(csv, req, layout);
  lab.header = table.header;
  lab.line = std::move(table.line);
  for (std::size_t k = 0; k < req.size(); ++k)
    lab.columns[req[k].name] = std::move(table.columns[k]);
  std::vector<fs::path> files{csv};
  if (meta_file) files.push_back(*meta_file);
  if (!m.pot_slope_V_per_deg && !m.pot_offset_V) {
    const fs::path p = m.pot_static_csv.value_or(dir / io::kPotStaticCsv);
    lab.pot_static_where = p.string();
    if (fs::exists(p, ec)) {
      lab.pot_static = io::read_pot_static_csv(p, adc.units == "counts", adc.volts_per_count);
      lab.pot_static_name = p.filename().string();
      check_utf8("file name", *lab.pot_static_name);
      files.push_back(p);
    }
    const fs::path six = p.parent_path() / io::kAccelSixPositionCsv;
    lab.six_position_where = six.string();
    if (lab.pot_static && lab.pot_static->accel && fs::exists(six, ec)) {
      lab.six_position = io::read_accel_six_position_csv(six);
      files.push_back(six);
    }
  }
  LoadedInputs out = calibration_inputs(lab, m);
  out.files_read = std::move(files);
  return out;
}

}  // namespace gyrorig::pipeline
