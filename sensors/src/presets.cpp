#include "gyrorig/sensors/presets.hpp"

#include <cmath>

#include "gyrorig/core/error.hpp"

namespace gyrorig::sensors {

namespace {

// What both InvenSense dual-axis parts share where no source separates them.
GyroAxisSpec invensense_axis(const std::string& output, int sense_axis, double supply_V) {
  GyroAxisSpec a;
  a.output = output;
  a.sense_axis = sense_axis;
  a.scale_tolerance_pct = 10.0;            // assumed: the usual +-10 % of consumer MEMS gyros
  a.rail_low_V = 0.05;                     // assumed: output amplifier swings to 50 mV of each rail
  a.rail_high_V = supply_V - 0.05;         // assumed: as above
  a.noise_density_dps_per_rtHz = 0.01;     // assumed: 0.01-0.03 deg/s/rtHz is typical of the era
  a.bias_instability_dps = 0.03;           // assumed: ~100 deg/h, consumer MEMS of 2006-2008
  a.bias_instability_tau_min_s = 0.1;      // assumed: flicker band wide enough for a 1-300 s floor
  a.bias_instability_tau_max_s = 1000.0;   // assumed: as above
  a.rate_random_walk_dps_per_rts = 0.003;  // assumed: ~0.02 deg/s drift over a minute
  a.bias_tc_dps_per_C = 0.05;              // assumed: a few deg/s over the operating range
  a.scale_tc_pct_per_C = 0.03;             // assumed: ~2 % over the operating range
  a.nonlinearity_pct_fs = 1.0;  // IDG-300: "about 1 % of full scale"; assumed the same for IDG-500
  // assumed: 1 % cross-axis to each other chip axis, the usual MEMS figure
  a.cross_axis_pct = {1.0, 1.0, 1.0};
  a.cross_axis_pct[static_cast<std::size_t>(sense_axis)] = 0.0;
  // assumed: 0.1 deg/s/g linear-acceleration sensitivity along every axis, typical of
  // vibratory MEMS gyros; the direction is not given anywhere
  a.g_sensitivity_dps_per_g = {0.1, 0.1, 0.1};
  return a;
}

GyroSpec idg300(double supply_V) {
  GyroSpec g;
  g.part = "IDG-300";
  for (int i = 0; i < 2; ++i) {
    GyroAxisSpec a = invensense_axis(i == 0 ? "x" : "y", i, supply_V);
    a.nominal_scale_V_per_dps = a.scale_V_per_dps = 0.002;  // 2.0 mV/(deg/s)
    a.nominal_zero_rate_V = a.zero_rate_V = 1.5;            // 1.5 V
    a.full_scale_dps = 500.0;                               // +-500 deg/s
    a.saturation_dps = 550.0;  // assumed: 10 % headroom beyond full scale before clipping
    a.lpf = {1, 140.0};        // ~140 Hz output bandwidth; order assumed: one RC (100 ohm output)
    g.axes.push_back(a);
  }
  return g;
}

GyroSpec idg500(double supply_V) {
  GyroSpec g;
  g.part = "IDG-500";
  const char* const names[] = {"x", "y", "x45", "y45"};
  for (int i = 0; i < 4; ++i) {
    const bool amplified = i >= 2;
    GyroAxisSpec a = invensense_axis(names[i], i % 2, supply_V);
    a.logged = !amplified;  // the paper used X-OUT and Y-OUT
    a.nominal_scale_V_per_dps = a.scale_V_per_dps = amplified ? 0.0091 : 0.002;
    a.nominal_zero_rate_V = a.zero_rate_V = 1.35;  // Vref, factory set
    a.full_scale_dps = amplified ? 110.0 : 500.0;
    a.saturation_dps = 1.1 * a.full_scale_dps;  // assumed: 10 % headroom, as for the IDG-300
    a.lpf = {2, 140.0};  // assumed: the built-in filter at the IDG-300's 140 Hz, second order
    g.axes.push_back(a);
  }
  return g;
}

AccelSpec adxl(const std::string& part, double supply_V, double noise_xy, double noise_z) {
  AccelSpec s;
  s.part = part;
  const double ratio = supply_V / 3.0;
  const char* const names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    AccelAxisSpec a;
    a.output = names[i];
    a.sense_axis = i;
    a.nominal_scale_V_per_g = a.scale_V_per_g = 0.300 * ratio;  // 300 mV/g at 3 V, ratiometric
    a.nominal_zero_g_V = a.zero_g_V = 0.5 * supply_V;           // Vs / 2
    // Datasheet densities are one-sided (rms in a band B = D sqrt(B)); the Allan-convention
    // density used here is D / sqrt(2) (docs/sensors.md).
    a.noise_density_g_per_rtHz = (i == 2 ? noise_z : noise_xy) / std::sqrt(2.0);
    a.range_g = 3.6;                     // +-3.6 g typical
    a.rail_low_V = 0.1;                  // assumed: output swings to 0.1 V of each rail
    a.rail_high_V = supply_V - 0.1;      // assumed: as above
    a.cross_axis_pct = {1.0, 1.0, 1.0};  // assumed: +-1 %, the usual figure for these parts
    a.cross_axis_pct[static_cast<std::size_t>(i)] = 0.0;
    // assumed: 50 Hz, one pole: the breakout's 0.1 uF filter capacitors (not in the sources)
    a.lpf = {1, 50.0};
    s.axes.push_back(a);
  }
  return s;
}

}  // namespace

std::vector<std::string> gyro_preset_names() { return {"IDG-300", "IDG-500"}; }
std::vector<std::string> accel_preset_names() { return {"ADXL330", "ADXL335"}; }

GyroSpec gyro_preset(const std::string& part, double supply_V) {
  if (part == "IDG-300") return idg300(supply_V);
  if (part == "IDG-500") return idg500(supply_V);
  throw core::InputError("board.gyro.preset: unknown gyro preset '" + part +
                  "' (known: IDG-300, IDG-500)");
}

AccelSpec accel_preset(const std::string& part, double supply_V) {
  if (part == "ADXL330") return adxl(part, supply_V, 280e-6, 350e-6);
  // ADXL335: X/Y about 150 ug/rtHz at 3 V; Z assumed 1.25x X/Y, the ADXL330's Z/XY ratio.
  if (part == "ADXL335") return adxl(part, supply_V, 150e-6, 187.5e-6);
  throw core::InputError("board.accel.preset: unknown accelerometer preset '" + part +
                  "' (known: ADXL330, ADXL335)");
}

std::string default_gyro_part(const std::string& board_name) {
  return board_name.rfind("idg500", 0) == 0 ? "IDG-500" : "IDG-300";
}
std::string default_accel_part(const std::string& board_name) {
  return board_name.rfind("idg500", 0) == 0 ? "ADXL335" : "ADXL330";
}

PotentiometerSpec paper_potentiometer() {
  PotentiometerSpec p;
  p.supply_V = 3.3;  // assumed: the logger's 3.3 V rail, so the pot is ratiometric to the ADC
  p.electrical_travel_deg = 300.0;  // assumed: the usual single-turn track (the example)
  p.mounting_offset_deg = 0.0;      // as-built offsets are set per scene
  p.linearity_pct = 1.0;            // assumed: +-0.5-2 % is the catalogue range of single-turn pots
  p.wiper_noise_V_per_rtHz = 2e-6;  // assumed: a quiet conductive-plastic track
  return p;
}

OpAmpSpec paper_opamp() {
  OpAmpSpec o;
  o.nominal_gain = o.gain = 3.0;  // assumed: maps +-50 deg onto most of the 3.3 V input range
  o.reference_V = 1.65;      // assumed: a divider at half the pot's supply (wiper at mid-travel)
  o.output_offset_V = 1.65;  // assumed: mid-scale of the logger's input
  o.input_offset_V = 0.0;    // as-built offsets are set per scene
  o.input_noise_V_per_rtHz = 20e-9;  // assumed: a general-purpose op-amp
  o.rail_low_V = 0.05;               // assumed: rail-to-rail output on the 3.3 V supply
  o.rail_high_V = 3.25;              // assumed: as above
  o.lpf = {1, 200.0};  // assumed: an RC at the output, well above the swing's frequencies
  return o;
}

LoggerSpec paper_logger() {
  LoggerSpec l;
  l.sample_rate_Hz = 200.0;  // the paper's 200 Hz
  l.adc_bits = 12;           // assumed: a microcontroller's SAR ADC
  l.vref_V = 3.3;            // assumed: its 3.3 V reference
  l.input_min_V = 0.0;       // assumed: unipolar 0 .. vref
  l.input_max_V = 3.3;       // assumed: as above
  l.channel_skew_s = 20e-6;  // assumed: channels converted back to back, ~20 us each
  l.clock_offset_s = 0.0;
  l.clock_drift_ppm = 20.0;  // assumed: an uncalibrated crystal
  l.anti_alias = {};         // assumed: none; the paper does not mention one
  return l;
}

PotStaticSpec paper_pot_static() {
  PotStaticSpec s;
  s.angle_min_deg = -40.0;  // the paper: -40 .. +40 deg
  s.angle_max_deg = 40.0;
  s.angle_step_deg = 10.0;  // assumed: 10 deg steps (the default)
  s.trials = 5;             // the paper: five trials
  s.hold_s = 2.0;           // assumed: long enough to average the noise, short for a lab
  // assumed: a protractor read to about half a degree; with the op-amp's 33 mV/deg this gives
  // the paper's largest trial-to-trial standard deviation of about 0.011 V
  s.angle_setting_std_deg = 0.25;
  return s;
}

double paper_board_supply_V() {
  return 3.0;  // assumed: the gyros' 3.0 V supply (the breakouts carry a regulator)
}

SuiteSpec paper_suite(const std::string& board_name) {
  SuiteSpec s;
  s.potentiometer = paper_potentiometer();
  s.opamp = paper_opamp();
  s.logger = paper_logger();
  s.pot_static = paper_pot_static();
  s.board.name = board_name;
  s.board.supply_V = paper_board_supply_V();
  s.board.gyro = gyro_preset(default_gyro_part(board_name), s.board.supply_V);
  s.board.accel = accel_preset(default_accel_part(board_name), s.board.supply_V);
  return s;
}

}  // namespace gyrorig::sensors
