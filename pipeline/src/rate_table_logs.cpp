// A real rate table's logs by the mapping alone (docs/campaigns.md).
#include "gyrorig/pipeline/rate_table_logs.hpp"

#include <fmt/format.h>

#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/fields.hpp"
#include "gyrorig/core/file_name.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/io/csv.hpp"
#include "input_units.hpp"
#include "time_checks.hpp"

namespace gyrorig::pipeline {

using core::InputError;
namespace fs = std::filesystem;

namespace {

struct LogFile {
  Eigen::VectorXd t_s;                // the file's own clock, in s
  std::vector<Eigen::VectorXd> gyro;  // in the mapping's gyro order, V or deg/s
};

// Parsed values take 8 bytes where their text took at least 2 (a digit and a separator).
void check_memory(const io::RateTableLogs& logs) {
  std::uintmax_t bytes = 0;
  std::error_code ec;
  for (const auto& f : logs.files) {
    const auto size = fs::file_size(f.file, ec);
    if (!ec) bytes += size;
  }
  if (const std::string why = core::memory_problem(4 * bytes); !why.empty()) {
    throw InputError("the mapping's rate_table files " + why);
  }
}

LogFile read_log(const io::RateTableLogFile& f, const io::InputMapping& m, const detail::Adc& adc,
                 bool dps) {
  const std::string where = f.file.string();
  std::vector<io::ColumnRequest> req;
  const std::string time_column = m.time_column.value_or("t_s");
  if (!time_column.empty()) req.push_back({time_column, "name it in the mapping's time.column"});
  for (const auto& g : m.gyros) req.push_back({g.column, "name it in the mapping's gyros"});
  io::CsvLayout layout;
  layout.whitespace = m.delimiter.value_or("comma") == "whitespace";
  layout.header = m.header.value_or(true);
  io::CsvColumns table = io::read_csv(f.file, req, layout);
  const auto rows = static_cast<Eigen::Index>(table.line.size());
  if (rows < 3) throw InputError(where + ": fewer than 3 rows of data (" + f.key + ")");
  LogFile out;
  std::size_t k = 0;
  if (!time_column.empty()) {
    out.t_s = table.columns[k++] * detail::time_scale(m);
    check_time(where, table.line, out.t_s, time_column);
    check_time_unit(where, out.t_s, time_column, m.time_unit.value_or("s"));
  } else {
    if (!m.sample_rate_Hz)
      throw InputError("no time column: give the logger's time.sample_rate_Hz");
    out.t_s =
        Eigen::VectorXd::LinSpaced(rows, 0.0, static_cast<double>(rows - 1)) / *m.sample_rate_Hz;
  }
  for (const auto& g : m.gyros) {
    Eigen::VectorXd v = table.columns[k++];
    if (dps) {
      check_digital_rates(where, table.line, v, g.column);
    } else {
      v *= adc.to_V;
      check_voltages(where, table.line, v, g.column);
      check_not_clipped(where, table.line, v, g.column, adc.clip_low_V, adc.clip_high_V);
    }
    out.gyro.push_back(std::move(v));
  }
  return out;
}

// Two keys a digital gyro's pendulum recording needs would be read by nothing here, so they
// are refused rather than ignored: the table has no pot, and a step's mean takes its error from
// the scatter of the samples it averages, in which a dithered output step already is (an
// undithered one, a constant reading, would need a line the method does not have).
void refuse_pendulum_units(const io::InputMapping& m) {
  if (m.pot_units) {
    throw InputError("--pot-units " + core::excerpt(*m.pot_units) +
                     " (mapping: pot.units): a rate table's logs have no pot; drop it");
  }
  if (m.gyro_lsb_dps) {
    throw InputError(
        "--gyro-lsb-dps (mapping: datasheet.lsb_dps): a rate table's step means take their "
        "error from the samples' own scatter, which holds a dithered output step; the method "
        "has no quantisation line to give it to, so drop it");
  }
}

// The file's window on the common time line starting at `t0_s`.
void add_window(const io::RateTableLogFile& f, double settle_s, double t0_s, double t1_s,
                RateTableProfile& profile) {
  if (f.turns) {
    profile.turns.push_back({t0_s, t1_s, 360.0 * *f.turns});
    return;
  }
  if (!(t1_s - t0_s > 2.0 * settle_s)) {
    throw InputError(f.file.string() + ": " + f.key + ": the file spans " +
                     fmt::format("{:.4g}", t1_s - t0_s) +
                     " s, no longer than its two settle "
                     "margins (rate_table.settle_s " +
                     core::format_number(settle_s) + " s at each end): no stable window is left");
  }
  profile.steps.push_back({*f.rate_dps, t0_s + settle_s, t1_s - settle_s});
}

}  // namespace

RateTableLogInputs load_rate_table_logs(const io::InputMapping& m) {
  if (!m.rate_table) throw std::logic_error("load_rate_table_logs: the mapping has no rate_table");
  const io::RateTableLogs& logs = *m.rate_table;
  if (m.gyros.empty()) {
    throw InputError(
        "the mapping's gyros: name each gyro's column (a rate table's logs have no "
        "recording.json to say which)");
  }
  // A gyro's name keys calibration.json: refused before any file is read.
  for (const auto& g : m.gyros) {
    if (const std::string why = core::plain_file_name_problem(g.name); !why.empty())
      throw InputError("gyro name '" + g.name + "' " + why);
  }
  const bool dps = m.units.value_or("V") == "dps";
  if (dps) refuse_pendulum_units(m);
  const detail::Adc adc = dps ? detail::Adc{} : detail::adc_of(m, io::RecordingMeta{});
  check_memory(logs);
  RateTableLogInputs out;
  out.output_unit = dps ? "dps" : "V";
  std::vector<LogFile> files;
  Eigen::Index rows = 0;
  for (const auto& f : logs.files) {
    files.push_back(read_log(f, m, adc, dps));
    rows += files.back().t_s.size();
    out.files_read.push_back(f.file);
  }
  // One time line: each file's own clock, shifted to follow the last by one sample step.
  out.input.t_s.resize(rows);
  for (const auto& g : m.gyros) {
    calib::GyroSignal s;
    s.name = g.name;
    s.V.resize(rows);
    s.datasheet = detail::datasheet_of(g, io::RecordingMeta{}, m);
    out.input.gyros.push_back(std::move(s));
    out.sources.gyro_columns.push_back(g.column);
  }
  bool turns_mode = false;
  for (const auto& f : logs.files) turns_mode |= f.turns.has_value();
  Eigen::Index at = 0;
  double next_s = 0.0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const LogFile& f = files[i];
    const Eigen::Index n = f.t_s.size();
    const double step_s = (f.t_s(n - 1) - f.t_s(0)) / static_cast<double>(n - 1);
    const double shift = next_s - f.t_s(0);
    out.input.t_s.segment(at, n) = f.t_s.array() + shift;
    for (std::size_t g = 0; g < f.gyro.size(); ++g) out.input.gyros[g].V.segment(at, n) = f.gyro[g];
    // In position mode the rate-0 files are the rests between the moves, which
    // calibrate_rate_table finds outside the moves' windows: they are not steps.
    if (!turns_mode || logs.files[i].turns)
      add_window(logs.files[i], logs.settle_s, f.t_s(0) + shift, f.t_s(n - 1) + shift, out.profile);
    next_s = f.t_s(n - 1) + shift + step_s;
    at += n;
  }
  out.sources.recording = logs.files.front().file.filename().string();
  out.sources.units = m.units.value_or("V");
  out.sources.rows = static_cast<long>(rows);
  return out;
}

std::vector<RateTableGyro> calibrate_rate_table_logs(const RateTableLogInputs& logs,
                                                     const io::RateTableLogs& files) {
  std::vector<RateTableGyro> gyros = calibrate_rate_table(logs.input, logs.profile);
  for (const RateTableGyro& g : gyros) {
    if (!g.steps) continue;
    const double k = g.steps->scale_V_per_dps.value, b = g.steps->bias_V.value;
    std::size_t step = 0;
    for (const auto& f : files.files) {
      const calib::RateStepMean& s = g.steps->steps[step++];
      const double line = k * s.rate_dps, read = s.mean_V - b;
      if (s.rate_dps != 0.0 && read * line < 0.0 && std::abs(read) > 0.5 * std::abs(line)) {
        throw InputError(f.file.string() + ": " + f.key + ": " + g.name + " reads " +
                         fmt::format("{:.4g}", read / k) +
                         " deg/s on the line through the "
                         "other files, but the file is given as " +
                         core::format_number(s.rate_dps) +
                         " deg/s: the table turned the other way (is its sign mislabelled?)");
      }
    }
  }
  return gyros;
}

}  // namespace gyrorig::pipeline
