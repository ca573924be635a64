#include "gyrorig/sensors/suite_spec.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "gyrorig/sensors/lowpass_filter.hpp"
#include "gyrorig/sensors/spec_error.hpp"
#include "validation.hpp"

namespace gyrorig::sensors {

namespace detail {

namespace {

std::string show(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

[[noreturn]] void fail(const std::string& path, const std::string& key, const std::string& what) {
  throw SpecError(path + "." + key + ": " + what);
}

void finite(const std::string& path, const std::string& key, double v) {
  if (!std::isfinite(v)) fail(path, key, "must be a finite number, got " + show(v));
}
void non_negative(const std::string& path, const std::string& key, double v) {
  finite(path, key, v);
  if (v < 0.0) fail(path, key, "must be at least 0, got " + show(v));
}
void positive(const std::string& path, const std::string& key, double v) {
  finite(path, key, v);
  if (!(v > 0.0)) fail(path, key, "must be above 0, got " + show(v));
}
void non_zero(const std::string& path, const std::string& key, double v) {
  finite(path, key, v);
  if (v == 0.0) fail(path, key, "must not be 0");
}
// A limit that may be infinite (switched off) but not NaN.
void limit(const std::string& path, const std::string& key, double v) {
  if (std::isnan(v)) fail(path, key, "must be a number, got NaN");
}
void rails(const std::string& path, double low, double high) {
  limit(path, "rail_low_V", low);
  limit(path, "rail_high_V", high);
  if (!(low < high)) {
    fail(path, "rail_high_V", "must be above rail_low_V (" + show(low) + "), got " + show(high));
  }
}
void cross_axis(const std::string& path, const std::array<double, 3>& c, int own) {
  for (int i = 0; i < 3; ++i) finite(path, "cross_axis_pct", c[static_cast<std::size_t>(i)]);
  if (c[static_cast<std::size_t>(own)] != 0.0) {
    fail(path, "cross_axis_pct", "the component along the axis itself must be 0");
  }
}
void sense_axis(const std::string& path, int a) {
  if (a < 0 || a > 2) fail(path, "sense_axis", "must be 0, 1 or 2 (x, y, z), got " + show(a));
}

}  // namespace

std::string gyro_axis_path(const GyroAxisSpec& axis) { return "board.gyro.axes." + axis.output; }
std::string accel_axis_path(const AccelAxisSpec& axis) { return "board.accel.axes." + axis.output; }

void validate_potentiometer(const PotentiometerSpec& pot, const OpAmpSpec& opamp) {
  const std::string p = "potentiometer";
  positive(p, "supply_V", pot.supply_V);
  positive(p, "electrical_travel_deg", pot.electrical_travel_deg);
  if (pot.electrical_travel_deg > 360.0) {
    fail(p, "electrical_travel_deg", "must be at most 360, got " + show(pot.electrical_travel_deg));
  }
  finite(p, "mounting_offset_deg", pot.mounting_offset_deg);
  finite(p, "linearity_pct", pot.linearity_pct);
  // A few % already bends the track by degrees; the shape stays monotonic to -8 .. +33 %.
  if (std::fabs(pot.linearity_pct) > 4.0) {
    fail(p, "linearity_pct",
         "must be between -4 and 4 (a monotonic track), got " + show(pot.linearity_pct));
  }
  non_negative(p, "wiper_noise_V_per_rtHz", pot.wiper_noise_V_per_rtHz);
  const std::string o = "opamp";
  positive(o, "nominal_gain", opamp.nominal_gain);
  positive(o, "gain", opamp.gain);
  finite(o, "reference_V", opamp.reference_V);
  finite(o, "output_offset_V", opamp.output_offset_V);
  finite(o, "input_offset_V", opamp.input_offset_V);
  non_negative(o, "input_noise_V_per_rtHz", opamp.input_noise_V_per_rtHz);
  rails(o, opamp.rail_low_V, opamp.rail_high_V);
}

void validate_gyro_axis(const GyroAxisSpec& a, const std::string& p) {
  if (a.output.empty()) fail(p, "output", "must not be empty");
  sense_axis(p, a.sense_axis);
  non_zero(p, "nominal_scale_V_per_dps", a.nominal_scale_V_per_dps);
  non_negative(p, "scale_tolerance_pct", a.scale_tolerance_pct);
  non_zero(p, "scale_V_per_dps", a.scale_V_per_dps);
  finite(p, "nominal_zero_rate_V", a.nominal_zero_rate_V);
  finite(p, "zero_rate_V", a.zero_rate_V);
  positive(p, "full_scale_dps", a.full_scale_dps);
  limit(p, "saturation_dps", a.saturation_dps);
  if (!(a.saturation_dps > 0.0)) fail(p, "saturation_dps", "must be above 0");
  rails(p, a.rail_low_V, a.rail_high_V);
  non_negative(p, "noise_density_dps_per_rtHz", a.noise_density_dps_per_rtHz);
  non_negative(p, "bias_instability_dps", a.bias_instability_dps);
  positive(p, "bias_instability_tau_min_s", a.bias_instability_tau_min_s);
  positive(p, "bias_instability_tau_max_s", a.bias_instability_tau_max_s);
  if (!(a.bias_instability_tau_max_s > a.bias_instability_tau_min_s)) {
    fail(p, "bias_instability_tau_max_s",
         "must be above bias_instability_tau_min_s (" + show(a.bias_instability_tau_min_s) + ")");
  }
  non_negative(p, "rate_random_walk_dps_per_rts", a.rate_random_walk_dps_per_rts);
  finite(p, "bias_tc_dps_per_C", a.bias_tc_dps_per_C);
  finite(p, "scale_tc_pct_per_C", a.scale_tc_pct_per_C);
  non_negative(p, "nonlinearity_pct_fs", a.nonlinearity_pct_fs);
  cross_axis(p, a.cross_axis_pct, a.sense_axis);
  for (double g : a.g_sensitivity_dps_per_g) finite(p, "g_sensitivity_dps_per_g", g);
}

void validate_accel_axis(const AccelAxisSpec& a, const std::string& p) {
  if (a.output.empty()) fail(p, "output", "must not be empty");
  sense_axis(p, a.sense_axis);
  non_zero(p, "nominal_scale_V_per_g", a.nominal_scale_V_per_g);
  non_zero(p, "scale_V_per_g", a.scale_V_per_g);
  finite(p, "nominal_zero_g_V", a.nominal_zero_g_V);
  finite(p, "zero_g_V", a.zero_g_V);
  non_negative(p, "noise_density_g_per_rtHz", a.noise_density_g_per_rtHz);
  limit(p, "range_g", a.range_g);
  if (!(a.range_g > 0.0)) fail(p, "range_g", "must be above 0");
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
  positive("board", "supply_V", b.supply_V);
  finite("board", "temperature_C", b.temperature_C);
  finite("board", "temperature_ramp_C_per_s", b.temperature_ramp_C_per_s);
  finite("board", "reference_temperature_C", b.reference_temperature_C);
  for (double m : b.gyro.misalignment_deg) finite("board.gyro", "misalignment_deg", m);
  for (double m : b.accel.misalignment_deg) finite("board.accel", "misalignment_deg", m);
  check_axes(b.gyro.axes, gyro_axis_path, validate_gyro_axis, "two gyro outputs");
  check_axes(b.accel.axes, accel_axis_path, validate_accel_axis, "two accelerometer axes");
}

void validate_logger(const LoggerSpec& l, double internal_rate_Hz) {
  const std::string p = "logger";
  positive(p, "sample_rate_Hz", l.sample_rate_Hz);
  if (l.sample_rate_Hz > internal_rate_Hz) {
    fail(p, "sample_rate_Hz",
         show(l.sample_rate_Hz) + " Hz is above the internal rate " + show(internal_rate_Hz) +
             " Hz");
  }
  if (l.adc_bits < 1 || l.adc_bits > 24) {
    fail(p, "adc_bits", "must be between 1 and 24, got " + show(l.adc_bits));
  }
  positive(p, "vref_V", l.vref_V);
  finite(p, "input_min_V", l.input_min_V);
  finite(p, "input_max_V", l.input_max_V);
  if (!(l.input_max_V > l.input_min_V)) {
    fail(p, "input_max_V", "must be above input_min_V (" + show(l.input_min_V) + ")");
  }
  non_negative(p, "channel_skew_s", l.channel_skew_s);
  non_negative(p, "clock_offset_s", l.clock_offset_s);
  finite(p, "clock_drift_ppm", l.clock_drift_ppm);
  if (std::fabs(l.clock_drift_ppm) > 1e4) {
    fail(p, "clock_drift_ppm", "must be between -10000 and 10000, got " + show(l.clock_drift_ppm));
  }
}

void validate_pot_static(const PotStaticSpec& s) {
  const std::string p = "pot_static";
  finite(p, "angle_min_deg", s.angle_min_deg);
  finite(p, "angle_max_deg", s.angle_max_deg);
  if (s.angle_max_deg < s.angle_min_deg) {
    fail(p, "angle_max_deg", "must be at least angle_min_deg (" + show(s.angle_min_deg) + ")");
  }
  positive(p, "angle_step_deg", s.angle_step_deg);
  if ((s.angle_max_deg - s.angle_min_deg) / s.angle_step_deg > 1000.0) {
    fail(p, "angle_step_deg", "gives more than 1000 angles");
  }
  if (s.trials < 1 || s.trials > 1000) {
    fail(p, "trials", "must be between 1 and 1000, got " + show(s.trials));
  }
  positive(p, "hold_s", s.hold_s);
  non_negative(p, "angle_setting_std_deg", s.angle_setting_std_deg);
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
  return s;
}

void validate_bounds(const SuiteSpec& spec) {
  detail::validate_potentiometer(spec.potentiometer, spec.opamp);
  detail::validate_board(spec.board);
  detail::validate_logger(spec.logger, std::numeric_limits<double>::infinity());
  detail::validate_pot_static(spec.pot_static);
  auto filter = [](const FilterSpec& f, const std::string& path) {
    if (f.order < 0 || f.order > 4) {
      throw SpecError(path + ".order: must be 0 (no filter) to 4, got " + std::to_string(f.order));
    }
    if (f.order > 0 && !(f.corner_Hz > 0.0 && std::isfinite(f.corner_Hz))) {
      throw SpecError(path + ".corner_Hz: must be above 0 Hz when the order is above 0");
    }
  };
  filter(spec.opamp.lpf, "opamp.lpf");
  filter(spec.logger.anti_alias, "logger.anti_alias");
  for (const auto& a : spec.board.gyro.axes) filter(a.lpf, detail::gyro_axis_path(a) + ".lpf");
  for (const auto& a : spec.board.accel.axes) filter(a.lpf, detail::accel_axis_path(a) + ".lpf");
}

void validate(const SuiteSpec& spec, double internal_rate_Hz) {
  if (!(internal_rate_Hz > 0.0) || !std::isfinite(internal_rate_Hz)) {
    throw SpecError("internal rate: must be above 0 Hz, got " + detail::show(internal_rate_Hz));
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
