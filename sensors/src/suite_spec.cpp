#include "gyrorig/sensors/suite_spec.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "field_checks.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/sensors/lowpass_filter.hpp"
#include "validation.hpp"

namespace gyrorig::sensors {

namespace detail {

std::string show(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

void fail(const std::string& path, const std::string& key, const std::string& what) {
  throw core::InputError(path + "." + key + ": " + what);
}

namespace {

std::string bounds(const core::Range& r, double v) {
  if (r.min_exclusive && !(v > r.min)) return "must be above " + show(r.min) + ", got " + show(v);
  if (r.bounded_below() && r.bounded_above() && !r.min_exclusive) {
    return "must be between " + show(r.min) + " and " + show(r.max) + ", got " + show(v);
  }
  if (v < r.min) return "must be at least " + show(r.min) + ", got " + show(v);
  return "must be at most " + show(r.max) + ", got " + show(v);
}

// A scene's ranges also bound what is plausible in a file; a struct built in code may go beyond
// them (a 0-20 V logger) but not below zero where the sign matters.
core::Range enforced(const core::FieldInfo& info) {
  if (info.has(core::kHardRange)) return info.range;
  if (info.range.min == 0.0)
    return {0.0, std::numeric_limits<double>::infinity(), info.range.min_exclusive};
  return core::Range::any();
}

void rails(const std::string& path, double low, double high) {
  if (!(low < high)) {
    fail(path, "rail_high_V", "must be above rail_low_V (" + show(low) + "), got " + show(high));
  }
}
void cross_axis(const std::string& path, const std::array<double, 3>& c, int own) {
  if (c[static_cast<std::size_t>(own)] != 0.0) {
    fail(path, "cross_axis_pct", "the component along the axis itself must be 0");
  }
}

}  // namespace

void FieldChecker::field(const char* key, double v, const core::FieldInfo& info) const {
  const bool off = info.has(core::kOffAtInfinity);
  if (std::isnan(v)) {
    fail(path_, key, off ? "must be a number, got NaN" : "must be a finite number, got " + show(v));
  }
  if (off) {
    // Infinity switches a limit off; minus infinity only where negative values mean something.
    if (std::isinf(v) && (v > 0.0 || info.range.min < 0.0)) return;
  } else if (!std::isfinite(v)) {
    fail(path_, key, "must be a finite number, got " + show(v));
  }
  if (info.has(core::kNonZero) && v == 0.0) fail(path_, key, "must not be 0");
  const core::Range r = enforced(info);
  if (!r.contains(v)) fail(path_, key, bounds(r, v));
}

void FieldChecker::field(const char* key, int v, const core::FieldInfo& info) const {
  const core::Range r = enforced(info);
  if (!r.contains(v)) fail(path_, key, bounds(r, v));
}

std::string gyro_axis_path(const GyroAxisSpec& axis) { return "board.gyro.axes." + axis.output; }
std::string accel_axis_path(const AccelAxisSpec& axis) { return "board.accel.axes." + axis.output; }

void validate_potentiometer(const PotentiometerSpec& pot, const OpAmpSpec& opamp) {
  check_fields("potentiometer", pot);
  check_fields("opamp", opamp);
  rails("opamp", opamp.rail_low_V, opamp.rail_high_V);
}

void validate_gyro_axis(const GyroAxisSpec& a, const std::string& p) {
  if (a.output.empty()) fail(p, "output", "must not be empty");
  check_fields(p, a);
  rails(p, a.rail_low_V, a.rail_high_V);
  if (!(a.bias_instability_tau_max_s > a.bias_instability_tau_min_s)) {
    fail(p, "bias_instability_tau_max_s",
         "must be above bias_instability_tau_min_s (" + show(a.bias_instability_tau_min_s) + ")");
  }
  cross_axis(p, a.cross_axis_pct, a.sense_axis);
}

void validate_accel_axis(const AccelAxisSpec& a, const std::string& p) {
  if (a.output.empty()) fail(p, "output", "must not be empty");
  check_fields(p, a);
  rails(p, a.rail_low_V, a.rail_high_V);
  cross_axis(p, a.cross_axis_pct, a.sense_axis);
}

// Each axis in bounds, and no two with the same output name (they would share a column).
template <typename Axis, typename Path, typename Check>
void check_axes(const std::vector<Axis>& axes, Path path, Check check, const char* what) {
  for (std::size_t i = 0; i < axes.size(); ++i) {
    check(axes[i], path(axes[i]));
    for (std::size_t j = 0; j < i; ++j) {
      if (axes[j].output == axes[i].output) {
        fail(path(axes[i]), "output", std::string(what) + " are named '" + axes[i].output + "'");
      }
    }
  }
}

void validate_board(const BoardSpec& b) {
  if (b.name.empty()) fail("board", "name", "must not be empty");
  check_fields("board", b);
  check_axes(b.gyro.axes, gyro_axis_path, validate_gyro_axis, "two gyro outputs");
  check_axes(b.accel.axes, accel_axis_path, validate_accel_axis, "two accelerometer axes");
}

void validate_logger(const LoggerSpec& l, double internal_rate_Hz) {
  const std::string p = "logger";
  check_fields(p, l);
  if (l.sample_rate_Hz > internal_rate_Hz) {
    fail(p, "sample_rate_Hz",
         show(l.sample_rate_Hz) + " Hz is above the internal rate " + show(internal_rate_Hz) +
             " Hz");
  }
  if (!(l.input_max_V > l.input_min_V)) {
    fail(p, "input_max_V", "must be above input_min_V (" + show(l.input_min_V) + ")");
  }
}

void validate_pot_static(const PotStaticSpec& s) {
  const std::string p = "pot_static";
  check_fields(p, s);
  if (s.angle_max_deg < s.angle_min_deg) {
    fail(p, "angle_max_deg", "must be at least angle_min_deg (" + show(s.angle_min_deg) + ")");
  }
  if ((s.angle_max_deg - s.angle_min_deg) / s.angle_step_deg > 1000.0) {
    fail(p, "angle_step_deg", "gives more than 1000 angles");
  }
}

void validate_encoder(const EncoderSpec& e) {
  check_fields("encoder", e);
  // Half a count: beyond it an edge would pass its neighbour and the count run backwards
  // while the shaft runs forwards (the apparent angle stops being monotonic at 1 / lines rad).
  const double half_count_arcsec = 648000.0 / (4.0 * e.lines_per_rev);
  if (!(e.interpolation_error_arcsec < half_count_arcsec)) {
    fail("encoder", "interpolation_error_arcsec",
         "must be below half a count (" + show(half_count_arcsec) + " arcsec at " +
             std::to_string(e.lines_per_rev) + " lines), got " +
             show(e.interpolation_error_arcsec));
  }
}

}  // namespace detail

SuiteSpec make_ideal(SuiteSpec s) {
  s.potentiometer.mounting_offset_deg = 0.0;
  s.potentiometer.linearity_pct = 0.0;
  s.potentiometer.wiper_noise_V_per_rtHz = 0.0;
  s.opamp.input_offset_V = 0.0;
  s.opamp.input_noise_V_per_rtHz = 0.0;
  s.opamp.rail_low_V = -kNoRail;
  s.opamp.rail_high_V = kNoRail;
  s.opamp.lpf = FilterSpec{};
  s.board.temperature_ramp_C_per_s = 0.0;
  s.board.temperature_C = s.board.reference_temperature_C;
  s.board.gyro.misalignment_deg = {0.0, 0.0, 0.0};
  for (auto& a : s.board.gyro.axes) {
    a.saturation_dps = kNoRail;
    a.rail_low_V = -kNoRail;
    a.rail_high_V = kNoRail;
    a.noise_density_dps_per_rtHz = 0.0;
    a.bias_instability_dps = 0.0;
    a.rate_random_walk_dps_per_rts = 0.0;
    a.bias_tc_dps_per_C = 0.0;
    a.scale_tc_pct_per_C = 0.0;
    a.nonlinearity_pct_fs = 0.0;
    a.cross_axis_pct = {0.0, 0.0, 0.0};
    a.g_sensitivity_dps_per_g = {0.0, 0.0, 0.0};
    a.lpf = FilterSpec{};
  }
  s.board.accel.misalignment_deg = {0.0, 0.0, 0.0};
  for (auto& a : s.board.accel.axes) {
    a.noise_density_g_per_rtHz = 0.0;
    a.range_g = kNoRail;
    a.rail_low_V = -kNoRail;
    a.rail_high_V = kNoRail;
    a.cross_axis_pct = {0.0, 0.0, 0.0};
    a.lpf = FilterSpec{};
  }
  s.logger.channel_skew_s = 0.0;
  s.logger.clock_offset_s = 0.0;
  s.logger.clock_drift_ppm = 0.0;
  s.logger.anti_alias = FilterSpec{};
  s.pot_static.angle_setting_std_deg = 0.0;
  if (s.pot_static.accelerometer) s.pot_static.accelerometer->six_position_setting_std_deg = 0.0;
  if (s.encoder) {
    s.encoder->eccentricity_arcsec = 0.0;
    s.encoder->interpolation_error_arcsec = 0.0;
    s.encoder->max_count_frequency_Hz = std::numeric_limits<double>::infinity();
    s.encoder->latency_s = 0.0;
  }
  return s;
}

void validate_bounds(const SuiteSpec& spec) {
  detail::validate_potentiometer(spec.potentiometer, spec.opamp);
  detail::validate_board(spec.board);
  detail::validate_logger(spec.logger, std::numeric_limits<double>::infinity());
  detail::validate_pot_static(spec.pot_static);
  if (spec.encoder) detail::validate_encoder(*spec.encoder);
  auto filter = [](const FilterSpec& f, const std::string& path) {
    if (f.order < 0 || f.order > 4) {
      throw core::InputError(path + ".order: must be 0 (no filter) to 4, got " +
                             std::to_string(f.order));
    }
    if (f.order > 0 && !(f.corner_Hz > 0.0 && std::isfinite(f.corner_Hz))) {
      throw core::InputError(path + ".corner_Hz: must be above 0 Hz when the order is above 0");
    }
  };
  filter(spec.opamp.lpf, "opamp.lpf");
  filter(spec.logger.anti_alias, "logger.anti_alias");
  for (const auto& a : spec.board.gyro.axes) filter(a.lpf, detail::gyro_axis_path(a) + ".lpf");
  for (const auto& a : spec.board.accel.axes) filter(a.lpf, detail::accel_axis_path(a) + ".lpf");
}

void validate(const SuiteSpec& spec, double internal_rate_Hz) {
  if (!(internal_rate_Hz > 0.0) || !std::isfinite(internal_rate_Hz)) {
    throw core::InputError("internal rate: must be above 0 Hz, got " +
                           detail::show(internal_rate_Hz));
  }
  validate_bounds(spec);
  detail::validate_logger(spec.logger, internal_rate_Hz);
  // Constructing each filter checks its order and corner against the internal Nyquist rate.
  LowPassFilter(spec.opamp.lpf, internal_rate_Hz, "opamp.lpf");
  LowPassFilter(spec.logger.anti_alias, internal_rate_Hz, "logger.anti_alias");
  for (const auto& a : spec.board.gyro.axes) {
    LowPassFilter(a.lpf, internal_rate_Hz, detail::gyro_axis_path(a) + ".lpf");
  }
  for (const auto& a : spec.board.accel.axes) {
    LowPassFilter(a.lpf, internal_rate_Hz, detail::accel_axis_path(a) + ".lpf");
  }
}

std::vector<double> pot_static_angles_deg(const PotStaticSpec& s) {
  std::vector<double> out;
  // Angles by index, not by accumulation, so -40 + 8 * 10 is exactly 40.
  const double span = (s.angle_max_deg - s.angle_min_deg) / s.angle_step_deg;
  const int n = static_cast<int>(std::floor(span + 1e-9)) + 1;
  for (int i = 0; i < n; ++i) out.push_back(s.angle_min_deg + i * s.angle_step_deg);
  return out;
}

}  // namespace gyrorig::sensors
