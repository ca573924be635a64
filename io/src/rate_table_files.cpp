// rate_steps.csv and rate_turns.csv: the rate table's commanded profile (docs/formats.md).
#include "gyrorig/io/rate_table_files.hpp"

#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/fields.hpp"
#include "gyrorig/io/csv.hpp"

namespace gyrorig::io {

namespace {

using core::format_number;
using core::InputError;

std::string row(double a, double t0, double t1) {
  return format_number(a) + "," + format_number(t0) + "," + format_number(t1) + "\n";
}

// The three columns, at least one row, each window after the last.
CsvColumns read_windows(const std::filesystem::path& file, const char* first) {
  const std::string hint = "the table's commanded profile (docs/formats.md)";
  CsvColumns c = read_csv(file, {{first, hint}, {"t0_s", hint}, {"t1_s", hint}});
  if (c.line.empty()) throw InputError(file.string() + ": no windows; give one row per window");
  double last_end = -INFINITY;
  for (std::size_t i = 0; i < c.line.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double t0 = c.columns[1](k), t1 = c.columns[2](k);
    const core::Where at{file.string(), static_cast<int>(c.line[i]), "t1_s"};
    if (!(t1 > t0)) throw InputError(at, "the window must end after it starts (t0_s)");
    if (!(t0 >= last_end)) {
      throw InputError(core::Where{file.string(), static_cast<int>(c.line[i]), "t0_s"},
                       "the window starts before the last one ends (" + format_number(last_end) +
                           " s): give them in time order, apart");
    }
    last_end = t1;
  }
  return c;
}

}  // namespace

std::vector<calib::RateStepWindow> step_windows(const sim::TableProfile& profile) {
  std::vector<calib::RateStepWindow> out;
  for (const auto& w : profile.windows) out.push_back({w.rate_dps, w.t0_s, w.t1_s});
  return out;
}

std::vector<calib::TurnWindow> turn_windows(const sim::TableProfile& profile) {
  std::vector<calib::TurnWindow> out;
  for (const auto& m : profile.moves) {
    // The rests either side are the segments that end where the move starts and start where
    // it ends; the rate is zero there, so the window's ends do not matter.
    double before = 0.0, after = 0.0;
    for (const auto& s : profile.segments) {
      if (s.t1_s == m.t0_s) before = s.t1_s - s.t0_s;
      if (s.t0_s == m.t1_s) after = s.t1_s - s.t0_s;
    }
    out.push_back({m.t0_s - before / 2.0, m.t1_s + after / 2.0, m.angle_deg});
  }
  return out;
}

std::string rate_steps_csv(const std::vector<calib::RateStepWindow>& windows) {
  std::string out = "rate_dps,t0_s,t1_s\n";
  for (const auto& w : windows) out += row(w.rate_dps, w.t0_s, w.t1_s);
  return out;
}

std::string rate_turns_csv(const std::vector<calib::TurnWindow>& windows) {
  std::string out = "angle_deg,t0_s,t1_s\n";
  for (const auto& w : windows) out += row(w.angle_deg, w.t0_s, w.t1_s);
  return out;
}

std::vector<calib::RateStepWindow> read_rate_steps(const std::filesystem::path& file) {
  const CsvColumns c = read_windows(file, "rate_dps");
  std::vector<calib::RateStepWindow> out;
  for (Eigen::Index k = 0; k < c.columns[0].size(); ++k) {
    out.push_back({c.columns[0](k), c.columns[1](k), c.columns[2](k)});
  }
  return out;
}

std::vector<calib::TurnWindow> read_rate_turns(const std::filesystem::path& file) {
  const CsvColumns c = read_windows(file, "angle_deg");
  std::vector<calib::TurnWindow> out;
  for (Eigen::Index k = 0; k < c.columns[0].size(); ++k) {
    const double a = c.columns[0](k), turns = a / 360.0;
    if (a == 0.0 || std::abs(turns - std::round(turns)) > 1e-9 * std::abs(turns)) {
      throw InputError(
          core::Where{file.string(), static_cast<int>(c.line[static_cast<std::size_t>(k)]),
                      "angle_deg"},
          format_number(a) + " is not a nonzero whole number of turns (360 N)");
    }
    out.push_back({c.columns[1](k), c.columns[2](k), a});
  }
  return out;
}

}  // namespace gyrorig::io
