#include "time_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/input_domains.hpp"

namespace gyrorig::pipeline {

using core::InputError;

namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

void check_time(const std::string& where, const std::vector<long>& line, const Eigen::VectorXd& t,
                const std::string& col) {
  const Eigen::Index n = t.size();
  if (n < 3) throw InputError(where + ": fewer than 3 rows of data");
  std::vector<double> dt(static_cast<std::size_t>(n - 1));
  for (Eigen::Index i = 1; i < n; ++i) {
    const double d = t(i) - t(i - 1);
    if (!(d > 0.0)) {
      throw InputError(where + " line " + std::to_string(line[static_cast<std::size_t>(i)]) +
                       ": time " + num(t(i)) + " s is " + (d == 0.0 ? "the same as" : "before") +
                       " the previous line's " + num(t(i - 1)) + " s (" +
                       (d == 0.0 ? "duplicated" : "non-monotonic") + " time in column '" + col +
                       "'); the time stamps must increase: remove the repeated or misordered rows");
    }
    dt[static_cast<std::size_t>(i - 1)] = d;
  }
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double med = sorted[sorted.size() / 2];
  for (Eigen::Index i = 1; i < n; ++i) {
    const double d = dt[static_cast<std::size_t>(i - 1)];
    if (std::abs(d - med) > 0.05 * med) {
      throw InputError(where + " line " + std::to_string(line[static_cast<std::size_t>(i)]) +
                       ": the time step is " + num(d) + " s where the usual step is " + num(med) +
                       " s (a gap, dropped samples or jitter); the filters need a uniform sample "
                       "clock: recalibrate a stretch without gaps");
    }
  }
}

void check_time_unit(const std::string& where, const Eigen::VectorXd& t_s,
                     const std::string& column, const std::string& unit) {
  // check_time has made the steps uniform: the mean step is the step.
  const double rate_Hz = static_cast<double>(t_s.size() - 1) / (t_s(t_s.size() - 1) - t_s(0));
  if (const std::string why = io::domain_problem(rate_Hz, io::domain::kSampleRateHz);
      !why.empty()) {
    throw InputError(where + ", column '" + column + "': its time steps in " + unit + " give " +
                     num(rate_Hz) + " samples per second, which " + why +
                     "; is the time unit right (--time-unit s, ms, us, or ticks with --tick-s)?");
  }
}

void check_not_constant(const std::string& where, const Eigen::VectorXd& v, const std::string& col,
                        const std::string& what) {
  if (v.size() > 0 && v.maxCoeff() - v.minCoeff() <= 0.0) {
    throw InputError(where + ", column '" + col + "': constant (" + num(v(0)) +
                     " on every line): " + what);
  }
}

void check_rest_period(const calib::TimeWindow& w, const Eigen::VectorXd& t_s,
                       const std::string& csv_name) {
  Eigen::Index inside = 0;
  for (Eigen::Index i = 0; i < t_s.size(); ++i)
    inside += (t_s(i) >= w.start_s && t_s(i) <= w.end_s);
  if (inside < 10) {
    throw InputError("rest period " + num(w.start_s) + ":" + num(w.end_s) + " s holds " +
                     std::to_string(inside) + " samples of " + csv_name + " (which spans " +
                     num(t_s(0)) + " to " + num(t_s(t_s.size() - 1)) +
                     " s); give a rest period inside the recording");
  }
}

void check_voltages(const std::string& where, const std::vector<long>& line,
                    const Eigen::VectorXd& v, const std::string& column) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (const std::string why = io::domain_problem(v(i), io::domain::kLoggerVoltageV);
        !why.empty()) {
      throw InputError(where + " line " + std::to_string(line[static_cast<std::size_t>(i)]) +
                       ", column '" + column + "': " + why);
    }
  }
}

void check_digital_rates(const std::string& where, const std::vector<long>& line,
                         const Eigen::VectorXd& v, const std::string& column) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i)) || std::abs(v(i)) > 1e6) {
      throw InputError(
          core::Where{where, static_cast<int>(line[static_cast<std::size_t>(i)]), column},
          "a digital gyro's rate must be finite and within +-1e6 deg/s");
    }
  }
}

void check_not_clipped(const std::string& where, const std::vector<long>& line,
                       const Eigen::VectorXd& v, const std::string& column, double low_V,
                       double high_V) {
  Eigen::Index at_low = 0, at_high = 0, first = -1;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const bool low = v(i) <= low_V, high = v(i) >= high_V;  // false for NaN bounds
    at_low += low;
    at_high += high;
    if ((low || high) && first < 0) first = i;
  }
  if (first < 0) return;
  const bool high = at_high > 0;
  throw InputError(where + " line " + std::to_string(line[static_cast<std::size_t>(first)]) +
                   ", column '" + column + "': " + std::to_string(at_low + at_high) +
                   " samples sit on the ADC's " + (high ? "top" : "bottom") + " code (" +
                   num(high ? high_V : low_V) +
                   " V): the signal was clipped (saturated), and a clipped swing cannot be "
                   "calibrated; record it again with the logger's input range (adc "
                   "input_min_V/input_max_V) around the whole signal");
}

void check_release(double release_t_s, const Eigen::VectorXd& t_s, const std::string& source,
                   const std::string& csv_name) {
  const double t0 = t_s(0), t1 = t_s(t_s.size() - 1);
  if (release_t_s >= t0 && release_t_s <= t1) return;
  throw InputError(source + ": release time " + num(release_t_s) + " s is outside " + csv_name +
                   ", which spans " + num(t0) + " to " + num(t1) +
                   " s; give the release on the recording's clock");
}

}  // namespace gyrorig::pipeline
