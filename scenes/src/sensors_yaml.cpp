// The `sensors:` section (scenes/README.md lists every key). Defaults come from the presets
// (sensors/presets.hpp): the paper rig's potentiometer, op-amp, logger and static calibration,
// and the board's datasheet parts, as-built equal to nominal until an axis says otherwise.
#include <cmath>
#include <limits>

#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/spec_error.hpp"
#include "sections.hpp"

namespace gyrorig::scene {

namespace {

using sensors::FilterSpec;

const Range kVolts = Range::between(-10.0, 10.0);
const Range kAny = {};
const char* const kAxisName[] = {"x", "y", "z"};

FilterSpec read_filter(YamlReader& parent, const std::string& key, const FilterSpec& def) {
  YamlReader r = parent.child(key);
  FilterSpec f;
  f.order = static_cast<int>(r.integer("order", def.order, 0, 4));
  f.corner_Hz = r.number("corner_Hz", def.corner_Hz, Range::non_negative());
  if (f.order > 0 && !(f.corner_Hz > 0.0)) {
    r.fail("corner_Hz", "must be above 0 Hz when the order is above 0");
  }
  r.finish();
  return f;
}

std::array<double, 3> read_vector(YamlReader& r, const std::string& key,
                                  const std::array<double, 3>& def, Range range) {
  const auto v = r.numbers(key, {def[0], def[1], def[2]}, range);
  return {v[0], v[1], v[2]};
}

// cross_axis_pct: {<other axis>: percent, <other axis>: percent}, the own axis absent.
std::array<double, 3> read_cross_axis(YamlReader& parent, int own,
                                      const std::array<double, 3>& def) {
  YamlReader r = parent.child("cross_axis_pct");
  std::array<double, 3> c{0.0, 0.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    if (i == own) continue;
    const auto u = static_cast<std::size_t>(i);
    c[u] = r.number(kAxisName[i], def[u], Range::between(-100.0, 100.0));
  }
  r.finish();  // the own axis' letter is an unknown key here
  return c;
}

void read_gyro_axis(YamlReader& r, sensors::GyroAxisSpec& a) {
  a.logged = r.boolean("logged", a.logged);
  a.nominal_scale_V_per_dps =
      r.number("nominal_scale_V_per_dps", a.nominal_scale_V_per_dps, Range::between(-1.0, 1.0));
  a.scale_tolerance_pct =
      r.number("scale_tolerance_pct", a.scale_tolerance_pct, Range::between(0.0, 100.0));
  a.scale_V_per_dps = r.number("scale_V_per_dps", a.scale_V_per_dps, Range::between(-1.0, 1.0));
  a.nominal_zero_rate_V = r.number("nominal_zero_rate_V", a.nominal_zero_rate_V, kVolts);
  a.zero_rate_V = r.number("zero_rate_V", a.zero_rate_V, kVolts);
  a.full_scale_dps = r.number("full_scale_dps", a.full_scale_dps, Range::positive());
  a.saturation_dps = r.number("saturation_dps", a.saturation_dps, Range::positive());
  a.rail_low_V = r.number("rail_low_V", a.rail_low_V, kVolts);
  a.rail_high_V = r.number("rail_high_V", a.rail_high_V, kVolts);
  a.noise_density_dps_per_rtHz =
      r.number("noise_density_dps_per_rtHz", a.noise_density_dps_per_rtHz, Range::non_negative());
  a.bias_instability_dps =
      r.number("bias_instability_dps", a.bias_instability_dps, Range::non_negative());
  a.bias_instability_tau_min_s =
      r.number("bias_instability_tau_min_s", a.bias_instability_tau_min_s, Range::positive());
  a.bias_instability_tau_max_s =
      r.number("bias_instability_tau_max_s", a.bias_instability_tau_max_s, Range::positive());
  a.rate_random_walk_dps_per_rts = r.number("rate_random_walk_dps_per_rts",
                                            a.rate_random_walk_dps_per_rts, Range::non_negative());
  a.bias_tc_dps_per_C = r.number("bias_tc_dps_per_C", a.bias_tc_dps_per_C, kAny);
  a.scale_tc_pct_per_C =
      r.number("scale_tc_pct_per_C", a.scale_tc_pct_per_C, Range::between(-10.0, 10.0));
  a.nonlinearity_pct_fs =
      r.number("nonlinearity_pct_fs", a.nonlinearity_pct_fs, Range::between(0.0, 10.0));
  a.cross_axis_pct = read_cross_axis(r, a.sense_axis, a.cross_axis_pct);
  a.g_sensitivity_dps_per_g = read_vector(r, "g_sensitivity_dps_per_g", a.g_sensitivity_dps_per_g,
                                          Range::between(-100.0, 100.0));
  a.lpf = read_filter(r, "lpf", a.lpf);
  r.finish();
}

void read_accel_axis(YamlReader& r, sensors::AccelAxisSpec& a) {
  a.logged = r.boolean("logged", a.logged);
  a.nominal_scale_V_per_g =
      r.number("nominal_scale_V_per_g", a.nominal_scale_V_per_g, Range::between(-10.0, 10.0));
  a.scale_V_per_g = r.number("scale_V_per_g", a.scale_V_per_g, Range::between(-10.0, 10.0));
  a.nominal_zero_g_V = r.number("nominal_zero_g_V", a.nominal_zero_g_V, kVolts);
  a.zero_g_V = r.number("zero_g_V", a.zero_g_V, kVolts);
  a.noise_density_g_per_rtHz =
      r.number("noise_density_g_per_rtHz", a.noise_density_g_per_rtHz, Range::non_negative());
  a.range_g = r.number("range_g", a.range_g, Range::positive());
  a.rail_low_V = r.number("rail_low_V", a.rail_low_V, kVolts);
  a.rail_high_V = r.number("rail_high_V", a.rail_high_V, kVolts);
  a.cross_axis_pct = read_cross_axis(r, a.sense_axis, a.cross_axis_pct);
  a.lpf = read_filter(r, "lpf", a.lpf);
  r.finish();
}

// One part of the board (gyro or accel): its preset by name, the package misalignment, then
// per-output overrides of the preset's values.
template <typename Part, typename Preset, typename ReadAxis>
Part read_part(YamlReader& board, const std::string& key, const std::string& default_part,
               const std::vector<std::string>& names, Preset preset, ReadAxis read_axis) {
  YamlReader r = board.child(key);
  Part spec = preset(r.choice("preset", default_part, names));
  spec.misalignment_deg =
      read_vector(r, "misalignment_deg", spec.misalignment_deg, Range::between(-45.0, 45.0));
  YamlReader axes = r.child("axes");
  for (auto& a : spec.axes) {
    YamlReader ax = axes.child(a.output);
    read_axis(ax, a);
  }
  axes.finish();  // an output the part does not have is an unknown key
  r.finish();
  return spec;
}

sensors::BoardSpec read_board(YamlReader& r, const sim::RigSpec& rig) {
  sensors::BoardSpec b;
  b.name = r.text("name", rig.imu.board);
  if (b.name != rig.imu.board) {
    r.fail("name", "board '" + b.name + "' is not the rig's IMU board rig.imu.board = '" +
                       rig.imu.board + "' (the sensors describe the board on the arm)");
  }
  b.supply_V = r.number("supply_V", sensors::paper_board_supply_V(), Range{0.0, 10.0, true});
  b.temperature_C = r.number("temperature_C", b.temperature_C, Range::between(-60.0, 150.0));
  b.temperature_ramp_C_per_s =
      r.number("temperature_ramp_C_per_s", b.temperature_ramp_C_per_s, Range::between(-1.0, 1.0));
  b.reference_temperature_C =
      r.number("reference_temperature_C", b.reference_temperature_C, Range::between(-60.0, 150.0));
  const double supply = b.supply_V;
  b.gyro = read_part<sensors::GyroSpec>(
      r, "gyro", sensors::default_gyro_part(b.name), sensors::gyro_preset_names(),
      [&](const std::string& part) { return sensors::gyro_preset(part, supply); }, read_gyro_axis);
  b.accel = read_part<sensors::AccelSpec>(
      r, "accel", sensors::default_accel_part(b.name), sensors::accel_preset_names(),
      [&](const std::string& part) { return sensors::accel_preset(part, supply); },
      read_accel_axis);
  r.finish();
  return b;
}

sensors::PotentiometerSpec read_potentiometer(YamlReader& r) {
  sensors::PotentiometerSpec p = sensors::paper_potentiometer();
  p.supply_V = r.number("supply_V", p.supply_V, Range{0.0, 30.0, true});
  p.electrical_travel_deg =
      r.number("electrical_travel_deg", p.electrical_travel_deg, Range{0.0, 360.0, true});
  p.mounting_offset_deg =
      r.number("mounting_offset_deg", p.mounting_offset_deg, Range::between(-180.0, 180.0));
  p.linearity_pct = r.number("linearity_pct", p.linearity_pct, Range::between(-4.0, 4.0));
  p.wiper_noise_V_per_rtHz =
      r.number("wiper_noise_V_per_rtHz", p.wiper_noise_V_per_rtHz, Range::non_negative());
  r.finish();
  return p;
}

sensors::OpAmpSpec read_opamp(YamlReader& r) {
  sensors::OpAmpSpec o = sensors::paper_opamp();
  o.nominal_gain = r.number("nominal_gain", o.nominal_gain, Range{0.0, 1e4, true});
  o.gain = r.number("gain", o.gain, Range{0.0, 1e4, true});
  o.reference_V = r.number("reference_V", o.reference_V, kVolts);
  o.output_offset_V = r.number("output_offset_V", o.output_offset_V, kVolts);
  o.input_offset_V = r.number("input_offset_V", o.input_offset_V, Range::between(-1.0, 1.0));
  o.input_noise_V_per_rtHz =
      r.number("input_noise_V_per_rtHz", o.input_noise_V_per_rtHz, Range::non_negative());
  o.rail_low_V = r.number("rail_low_V", o.rail_low_V, kVolts);
  o.rail_high_V = r.number("rail_high_V", o.rail_high_V, kVolts);
  o.lpf = read_filter(r, "lpf", o.lpf);
  r.finish();
  return o;
}

sensors::LoggerSpec read_logger(YamlReader& r) {
  sensors::LoggerSpec l = sensors::paper_logger();
  l.sample_rate_Hz = r.number("sample_rate_Hz", l.sample_rate_Hz, Range::positive());
  l.adc_bits = static_cast<int>(r.integer("adc_bits", l.adc_bits, 1, 24));
  l.vref_V = r.number("vref_V", l.vref_V, Range{0.0, 10.0, true});
  l.input_min_V = r.number("input_min_V", l.input_min_V, kVolts);
  l.input_max_V = r.number("input_max_V", l.vref_V, kVolts);  // default: 0 .. vref
  l.channel_skew_s = r.number("channel_skew_s", l.channel_skew_s, Range::between(0.0, 0.01));
  l.clock_offset_s = r.number("clock_offset_s", l.clock_offset_s, Range::between(0.0, 1.0));
  l.clock_drift_ppm = r.number("clock_drift_ppm", l.clock_drift_ppm, Range::between(-1e4, 1e4));
  l.anti_alias = read_filter(r, "anti_alias", l.anti_alias);
  r.finish();
  return l;
}

sensors::PotStaticSpec read_pot_static(YamlReader& r) {
  sensors::PotStaticSpec s = sensors::paper_pot_static();
  const Range angle = Range::between(-180.0, 180.0);
  s.angle_min_deg = r.number("angle_min_deg", s.angle_min_deg, angle);
  s.angle_max_deg = r.number("angle_max_deg", s.angle_max_deg, angle);
  s.angle_step_deg = r.number("angle_step_deg", s.angle_step_deg, Range{0.0, 360.0, true});
  s.trials = static_cast<int>(r.integer("trials", s.trials, 1, 1000));
  s.hold_s = r.number("hold_s", s.hold_s, Range{0.0, 3600.0, true});
  s.angle_setting_std_deg =
      r.number("angle_setting_std_deg", s.angle_setting_std_deg, Range::between(0.0, 10.0));
  r.finish();
  return s;
}

}  // namespace

sensors::SuiteSpec read_sensors(YamlReader& r, const sim::RigSpec& rig) {
  sensors::SuiteSpec s;
  const bool ideal = r.boolean("ideal", false);
  {
    YamlReader p = r.child("potentiometer");
    s.potentiometer = read_potentiometer(p);
  }
  {
    YamlReader o = r.child("opamp");
    s.opamp = read_opamp(o);
  }
  {
    YamlReader b = r.child("board");
    s.board = read_board(b, rig);
  }
  {
    YamlReader l = r.child("logger");
    s.logger = read_logger(l);
  }
  {
    YamlReader p = r.child("pot_static");
    s.pot_static = read_pot_static(p);
  }
  r.finish();
  if (ideal) s = sensors::make_ideal(s);
  // Checks across keys (rails in order, tau_max above tau_min, ...); the internal-rate checks
  // (filters below Nyquist) run when the trial is simulated.
  try {
    sensors::validate_bounds(s);
  } catch (const sensors::SpecError& e) {
    const std::string what = e.what();
    const auto colon = what.find(": ");
    r.fail(what.substr(0, colon), what.substr(colon + 2));
  }
  return s;
}

}  // namespace gyrorig::scene
