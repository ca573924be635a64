#pragma once
// The keys of the `sensors:` section, one list per struct of suite_spec.hpp: unit, range and
// doc of each field, walked by the scene reader, validate(), truth.json and scenes/README.md.
// The defaults are the presets' (presets.hpp): a board's parts come from the preset its
// `preset` key names, so a reader reloads the part when it reads that key. C++17.
#include <string>
#include <type_traits>

#include "gyrorig/core/fields.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/suite_spec.hpp"

namespace gyrorig::sensors {

namespace fields {
using core::FieldInfo;
using core::Range;
inline const Range kVolts = Range::between(-10.0, 10.0);
inline const Range kPercent = Range::between(-100.0, 100.0);
// Rails and clipping limits may be infinite: switched off (make_ideal).
inline FieldInfo rail(const char* doc, const char* other) {
  return FieldInfo("V", doc, kVolts).set(core::kOffAtInfinity).and_also(other);
}
}  // namespace fields

template <class V, class S, core::if_is<S, FilterSpec> = 0>
void visit_fields(V& v, S& f) {
  using namespace fields;
  v.field("order", f.order,
          FieldInfo("–", "Butterworth order; 0: no filter", Range::between(0, 4))
              .set(core::kHardRange));
  v.field("corner_Hz", f.corner_Hz,
          FieldInfo("Hz", "corner frequency", Range::non_negative())
              .and_also("> 0 when the order is above 0"));
}

template <class V, class S, core::if_is<S, PotentiometerSpec> = 0>
void visit_fields(V& v, S& p) {
  using namespace fields;
  v.field("supply_V", p.supply_V, {"V", "across the track", Range::above(0.0, 30.0)});
  v.field(
      "electrical_travel_deg", p.electrical_travel_deg,
      FieldInfo("deg", "end to end of the track", Range::above(0.0, 360.0)).set(core::kHardRange));
  v.field(
      "mounting_offset_deg", p.mounting_offset_deg,
      {"deg", "shaft angle at θ = 0 from mid-travel (as-built)", Range::between(-180.0, 180.0)});
  // A few % already bends the track by degrees; the shape stays monotonic to -8 .. +33 %.
  v.field("linearity_pct", p.linearity_pct,
          FieldInfo("% of supply",
                    "amplitude L of the independent-linearity error L·P3 over the travel "
                    "(docs/sensors.md)",
                    Range::between(-4.0, 4.0))
              .set(core::kHardRange));
  v.field("wiper_noise_V_per_rtHz", p.wiper_noise_V_per_rtHz,
          {"V/√Hz", "white wiper noise (Allan convention)", Range::non_negative()});
}

template <class V, class S, core::if_is<S, OpAmpSpec> = 0>
void visit_fields(V& v, S& o) {
  using namespace fields;
  const Range gain = Range::above(0.0, 1e4);
  v.field("nominal_gain", o.nominal_gain, {"–", "design gain (in recording.json)", gain});
  v.field("gain", o.gain, {"–", "as-built gain (resistor tolerances)", gain});
  v.field("reference_V", o.reference_V, {"V", "inverting input", kVolts});
  v.field("output_offset_V", o.output_offset_V, {"V", "output for wiper = reference", kVolts});
  v.field("input_offset_V", o.input_offset_V,
          {"V", "op-amp input offset (as-built)", Range::between(-1.0, 1.0)});
  v.field("input_noise_V_per_rtHz", o.input_noise_V_per_rtHz,
          {"V/√Hz", "input-referred white noise", Range::non_negative()});
  v.field("rail_low_V", o.rail_low_V, rail("output saturation, low", "< `rail_high_V`"));
  v.field("rail_high_V", o.rail_high_V, rail("output saturation, high", "> `rail_low_V`"));
  v.child("lpf", o.lpf, {"", "output low-pass (an RC at the output)"});
}

// What a part's preset fixes for each of its outputs: no scene keys.
template <class V, class S>
void visit_output_fields(V& v, S& a, const char* doc, unsigned output_flags) {
  using core::FieldInfo;
  v.field("output", a.output, FieldInfo("–", doc).set(core::kFixed | output_flags));
  v.field("sense_axis", a.sense_axis,
          FieldInfo("–", "the chip axis it senses (0, 1, 2: x, y, z)", core::Range::between(0, 2))
              .set(core::kFixed | core::kNotInTruth | core::kHardRange));
}

template <class V, class S, core::if_is<S, GyroAxisSpec> = 0>
void visit_fields(V& v, S& a) {
  using namespace fields;
  using core::kFixed, core::kNonZero, core::kNotInTruth, core::kOffAtInfinity;
  const Range scale = Range::between(-1.0, 1.0);
  visit_output_fields(v, a, "channel suffix: <board>_gyro_<output>", 0);
  v.field("logged", a.logged,
          FieldInfo("–", "wired to the logger")
              .set(kNotInTruth)
              .shown_default("true (`x45`, `y45`: false)"));
  v.field("nominal_scale_V_per_dps", a.nominal_scale_V_per_dps,
          FieldInfo("V/(°/s)", "datasheet sensitivity", scale)
              .set(kNonZero)
              .shown_default("0.002 (`x45`, `y45`: 0.0091)"));
  v.field("scale_tolerance_pct", a.scale_tolerance_pct,
          FieldInfo("%", "datasheet tolerance of the sensitivity", Range::between(0.0, 100.0))
              .set(kNotInTruth));
  v.field("scale_V_per_dps", a.scale_V_per_dps,
          FieldInfo("V/(°/s)", "**as-built** sensitivity; negative: inverted output", scale)
              .set(kNonZero)
              .shown_default("= nominal"));
  v.field(
      "nominal_zero_rate_V", a.nominal_zero_rate_V,
      FieldInfo("V", "datasheet zero-rate output", kVolts).shown_default("1.5 (IDG-500: 1.35)"));
  v.field("zero_rate_V", a.zero_rate_V,
          FieldInfo("V", "**as-built** zero-rate output at the reference temperature", kVolts)
              .shown_default("= nominal"));
  v.field("full_scale_dps", a.full_scale_dps,
          FieldInfo("°/s", "datasheet range, nonlinearity reference", Range::positive())
              .shown_default("500 (`x45`, `y45`: 110)"));
  v.field("saturation_dps", a.saturation_dps,
          FieldInfo("°/s", "the rate clips at ± this", Range::positive())
              .set(kOffAtInfinity)
              .shown_default("1.1 × full scale"));
  v.field("rail_low_V", a.rail_low_V, rail("output rail, low", "< `rail_high_V`"));
  v.field("rail_high_V", a.rail_high_V,
          rail("output rail, high", "> `rail_low_V`").shown_default("supply − 0.05"));
  v.field("noise_density_dps_per_rtHz", a.noise_density_dps_per_rtHz,
          {"°/s/√Hz", "white rate noise N (Allan deviation at 1 s)", Range::non_negative()});
  // The slow terms are bounded where they stop meaning anything, which also keeps their
  // arithmetic finite: 1e308 overflowed the walk's sum and wrote -nan into recording.csv. A
  // drift of 1000 °/s in a second (B or K) is twice the IDG parts' full scale, so the output
  // would sit on its rails; a correlation time under a microsecond is white noise at any
  // logger rate, and one over 10^7 s (four months) a constant bias in any recording.
  const Range slow_dps = Range::between(0.0, 1000.0);
  const Range tau_s = Range::between(1e-6, 1e7);
  v.field("bias_instability_dps", a.bias_instability_dps,
          {"°/s", "flicker coefficient B (Allan floor 0.664 B)", slow_dps});
  v.field("bias_instability_tau_min_s", a.bias_instability_tau_min_s,
          {"s", "shortest correlation time of the flicker bank", tau_s});
  v.field("bias_instability_tau_max_s", a.bias_instability_tau_max_s,
          FieldInfo("s", "longest correlation time of the flicker bank", tau_s)
              .and_also("> `bias_instability_tau_min_s`"));
  v.field("rate_random_walk_dps_per_rts", a.rate_random_walk_dps_per_rts,
          {"(°/s)/√s", "rate random walk K", slow_dps});
  v.field("bias_tc_dps_per_C", a.bias_tc_dps_per_C, {"°/s/°C", "zero-rate drift with temperature"});
  v.field("scale_tc_pct_per_C", a.scale_tc_pct_per_C,
          {"%/°C", "sensitivity drift with temperature", Range::between(-10.0, 10.0)});
  v.field("nonlinearity_pct_fs", a.nonlinearity_pct_fs,
          {"% of FS", "best-straight-line nonlinearity (cubic)", Range::between(0.0, 10.0)});
  // Hard: +-10 % is far beyond any MEMS part's, and at +-2e6 ppm one side's scale is 0.
  v.field("scale_asymmetry_ppm", a.scale_asymmetry_ppm,
          FieldInfo("ppm", "(K+ - K-) / K: positive rates see K (1 + a/2), negative K (1 - a/2)",
                    Range::between(-1e5, 1e5))
              .set(core::kHardRange));
  v.field("cross_axis_pct", a.cross_axis_pct,
          FieldInfo("%",
                    "sensitivity to the other two chip axes, % of the main sensitivity (keys: "
                    "the two letters other than the output's axis)",
                    kPercent)
              .axis_map(a.sense_axis)
              .shown_default("1 each"));
  v.field("g_sensitivity_dps_per_g", a.g_sensitivity_dps_per_g,
          {"°/s/g", "false rate per g of specific force along chip x, y, z", kPercent});
  v.child("lpf", a.lpf, {"", "the built-in output filter (IDG-300: order 1; IDG-500: order 2)"});
}

template <class V, class S, core::if_is<S, AccelAxisSpec> = 0>
void visit_fields(V& v, S& a) {
  using namespace fields;
  using core::kFixed, core::kNonZero, core::kNotInTruth, core::kOffAtInfinity;
  const Range scale = Range::between(-10.0, 10.0);
  visit_output_fields(v, a, "channel suffix: <board>_accel_<output>", kNotInTruth);
  v.field("logged", a.logged, FieldInfo("–", "wired to the logger").set(kNotInTruth));
  v.field("nominal_scale_V_per_g", a.nominal_scale_V_per_g,
          FieldInfo("V/g", "datasheet (ratiometric)", scale)
              .set(kNonZero)
              .shown_default("0.3 × supply / 3 V"));
  v.field("scale_V_per_g", a.scale_V_per_g,
          FieldInfo("V/g", "as-built", scale).set(kNonZero).shown_default("= nominal"));
  v.field("nominal_zero_g_V", a.nominal_zero_g_V,
          FieldInfo("V", "datasheet", kVolts).shown_default("supply / 2"));
  v.field("zero_g_V", a.zero_g_V, FieldInfo("V", "as-built", kVolts).shown_default("= nominal"));
  v.field("noise_density_g_per_rtHz", a.noise_density_g_per_rtHz,
          FieldInfo("g/√Hz", "white noise (Allan convention)", Range::non_negative())
              .shown_default("datasheet / √2: ADXL330 198e-6 (z 247e-6), ADXL335 106e-6 "
                             "(z 133e-6)"));
  v.field("range_g", a.range_g,
          FieldInfo("g", "the force clips at ± this", Range::positive()).set(kOffAtInfinity));
  v.field("rail_low_V", a.rail_low_V, rail("output rail, low", "< `rail_high_V`"));
  v.field("rail_high_V", a.rail_high_V,
          rail("output rail, high", "> `rail_low_V`").shown_default("supply − 0.1"));
  v.field(
      "cross_axis_pct", a.cross_axis_pct,
      FieldInfo("%", "as for the gyro", kPercent).axis_map(a.sense_axis).shown_default("1 each"));
  v.child("lpf", a.lpf, {"", "output low-pass (the board's filter capacitor)"});
}

// A chip on the board (GyroSpec, AccelSpec): the preset its defaults come from, the package's
// misalignment, and one mapping per output of the preset.
template <class V, class S, class Reload>
void visit_chip_fields(V& v, S& chip, const core::FieldInfo& preset, Reload reload,
                       const core::FieldInfo& axes) {
  using Axis = typename std::remove_cv_t<std::remove_reference_t<decltype(chip.axes)>>::value_type;
  v.preset("preset", chip, chip.part, preset, reload);
  v.field("misalignment_deg", chip.misalignment_deg,
          {"deg", "chip's rotation on the board (body-fixed x-y-z)",
           core::Range::between(-45.0, 45.0)});
  v.keyed("axes", chip.axes, axes, &Axis::output);
}

template <class V, class S, core::if_is<S, BoardSpec> = 0>
void visit_fields(V& v, S& b) {
  using namespace fields;
  const Range temperature = Range::between(-60.0, 150.0);
  v.field("name", b.name,
          FieldInfo("–", "channel prefix")
              .shown_default("`rig.imu.board`")
              .and_also("must equal `rig.imu.board`"));
  v.field(
      "supply_V", b.supply_V,
      {"V", "board supply (accelerometer ratiometric to it; gyro rails)", Range::above(0.0, 10.0)});
  v.field("temperature_C", b.temperature_C, {"°C", "board temperature at t = 0", temperature});
  v.field("temperature_ramp_C_per_s", b.temperature_ramp_C_per_s,
          {"°C/s", "linear warm-up", Range::between(-1.0, 1.0)});
  v.field("reference_temperature_C", b.reference_temperature_C,
          {"°C", "where zero-rate output and scale hold", temperature});
  // truth.json gives each part's values per channel.
  // The presets scale with the supply just read.
  const double supply_V = b.supply_V;
  v.child("gyro", b.gyro, FieldInfo("", "the rate gyro").set(core::kNotInTruth),
          [supply_V](auto& gv, auto& g) {
            visit_chip_fields(
                gv, g,
                FieldInfo("–", "datasheet preset")
                    .one_of(gyro_preset_names())
                    .shown_default("IDG-500 if `name` starts with `idg500`, else IDG-300"),
                [supply_V](GyroSpec& spec) { spec = gyro_preset(spec.part, supply_V); },
                FieldInfo("", "one output (any other name is an unknown key)")
                    .and_also("outputs: IDG-300 `x`, `y`; IDG-500 `x`, `y`, `x45`, `y45`"));
          });
  v.child("accel", b.accel, FieldInfo("", "the accelerometer").set(core::kNotInTruth),
          [supply_V](auto& av, auto& a) {
            visit_chip_fields(
                av, a,
                FieldInfo("–", "datasheet preset")
                    .one_of(accel_preset_names())
                    .shown_default("ADXL335 if `name` starts with `idg500`, else ADXL330"),
                [supply_V](AccelSpec& spec) { spec = accel_preset(spec.part, supply_V); },
                FieldInfo("", "one axis").and_also("outputs: `x`, `y`, `z`"));
          });
}

template <class V, class S, core::if_is<S, LoggerSpec> = 0>
void visit_fields(V& v, S& l) {
  using namespace fields;
  v.field("sample_rate_Hz", l.sample_rate_Hz,
          FieldInfo("Hz", "sample clock", Range::positive()).and_also("≤ internal rate"));
  v.field("adc_bits", l.adc_bits,
          FieldInfo("–", "resolution", Range::between(1, 24)).set(core::kHardRange));
  v.field("vref_V", l.vref_V, {"V", "ADC reference", Range::above(0.0, 10.0)});
  v.field("input_min_V", l.input_min_V,
          {"V", "bottom of the range mapped onto the codes; clips outside", kVolts});
  v.field("input_max_V", l.input_max_V,
          FieldInfo("V", "top of the range mapped onto the codes; clips outside", kVolts)
              .defaults_to(l.vref_V)
              .shown_default("`vref_V`")
              .and_also("> `input_min_V`"));
  v.field("channel_skew_s", l.channel_skew_s,
          {"s", "multiplex slot k is sampled k × skew after slot 0", Range::between(0.0, 0.01)});
  v.field("clock_offset_s", l.clock_offset_s,
          {"s", "true time of the first sample", Range::between(0.0, 1.0)});
  v.field("clock_drift_ppm", l.clock_drift_ppm,
          FieldInfo("ppm", "true period = (1 + drift) / rate", Range::between(-1e4, 1e4))
              .set(core::kHardRange));
  v.child("anti_alias", l.anti_alias, {"", "optional filter ahead of every input"});
}

template <class V, class S, core::if_is<S, PotStaticSpec> = 0>
void visit_fields(V& v, S& s) {
  using namespace fields;
  using core::kNotInTruth;
  const Range angle = Range::between(-180.0, 180.0);
  v.field("angle_min_deg", s.angle_min_deg,
          FieldInfo("deg", "first protractor angle", angle).set(kNotInTruth));
  v.field("angle_max_deg", s.angle_max_deg,
          FieldInfo("deg", "last protractor angle", angle)
              .set(kNotInTruth)
              .and_also("≥ `angle_min_deg`"));
  v.field("angle_step_deg", s.angle_step_deg,
          FieldInfo("deg", "step between the angles", Range::above(0.0, 360.0)).set(kNotInTruth));
  v.field("trials", s.trials,
          FieldInfo("–", "passes over the angles", Range::between(1, 1000))
              .set(kNotInTruth | core::kHardRange));
  v.field("hold_s", s.hold_s, {"s", "logged per angle", Range::above(0.0, 3600.0)});
  v.field("angle_setting_std_deg", s.angle_setting_std_deg,
          {"deg", "protractor setting error per hold", Range::between(0.0, 10.0)});
  v.optional("accelerometer", s.accelerometer,
             {"",
              "the board's accelerometer as an inclinometer at the holds, with its six-position "
              "pre-calibration; absent unless the section is given (`accelerometer: {}`: the "
              "defaults below)"});
}

template <class V, class S, core::if_is<S, AccelTiltSpec> = 0>
void visit_fields(V& v, S& s) {
  using namespace fields;
  v.field("reference", s.reference,
          FieldInfo("–",
                    "each hold's angle in the static fit: the accelerometer's, the protractor's, "
                    "or both combined")
              .set(core::kNotInTruth));
  v.field("average_s", s.average_s,
          {"s", "accelerometer samples averaged per hold", Range::above(0.0, 3600.0)});
  v.field("six_position_hold_s", s.six_position_hold_s,
          {"s", "logged per face of the six-position pre-calibration", Range::above(0.0, 3600.0)});
  v.field("six_position_setting_std_deg", s.six_position_setting_std_deg,
          {"deg", "the board's placement error on each face", Range::between(0.0, 10.0)});
}

// The encoder's datasheet sources: at EncoderSpec (suite_spec.hpp).
template <class V, class S, core::if_is<S, EncoderSpec> = 0>
void visit_fields(V& v, S& e) {
  using namespace fields;
  v.field("lines_per_rev", e.lines_per_rev,
          FieldInfo("lines", "lines (cycles) on the disc; ×4 decoding: 4 counts per line",
                    Range::between(1, 100000))
              .set(core::kHardRange));
  v.field("index_angle_deg", e.index_angle_deg,
          {"deg", "pendulum angle θ at the index pulse, where the counter was zeroed (homing)",
           Range::between(-180.0, 180.0)});
  v.field("eccentricity_arcsec", e.eccentricity_arcsec,
          {"″", "once-per-turn angle error A·sin(φ + phase), φ the shaft angle from the index",
           Range::between(0.0, 36000.0)});
  v.field("eccentricity_phase_deg", e.eccentricity_phase_deg,
          {"deg", "phase of the once-per-turn error", Range::between(-360.0, 360.0)});
  v.field("read_heads", e.read_heads,
          FieldInfo("heads",
                    "1, or 2 diametrically opposite heads whose counts are summed: the "
                    "once-per-turn error cancels, counts per revolution 4 · lines · heads",
                    Range::between(1, 2))
              .set(core::kHardRange));
  v.field("interpolation_error_arcsec", e.interpolation_error_arcsec,
          FieldInfo("″", "per-line angle error B·sin(lines·φ) (edge placement within a line)",
                    Range::non_negative())
              .and_also("< half a count (648000 / (4 · lines) ″)"));
  v.field("max_count_frequency_Hz", e.max_count_frequency_Hz,
          FieldInfo("Hz",
                    "line cycles per second the module follows; faster, counts are missed and "
                    "the sample is flagged (`encoder_overspeed`)",
                    Range::positive())
              .set(core::kOffAtInfinity));
  v.field("latency_s", e.latency_s,
          {"s", "the counter shows the shaft angle this long before the logger's tick",
           Range::between(0.0, 1.0)});
}

template <class V, class S, core::if_is<S, SuiteSpec> = 0>
void visit_fields(V& v, S& s) {
  v.child("potentiometer", s.potentiometer, {"", "the pivot's rotary potentiometer"});
  v.child("opamp", s.opamp,
          {"",
           "the differential stage: out = output_offset + gain (wiper − reference) + "
           "(1 + gain)(input_offset + noise)"});
  v.child("board", s.board, {"", "the IMU breakout on the arm (frame I of the rig)"});
  v.child("logger", s.logger, {"", "the paper's customised logger"});
  v.child("pot_static", s.pot_static,
          {"", "the static potentiometer calibration (pot_static.csv)"});
  v.optional("encoder", s.encoder,
             {"",
              "an incremental optical encoder on the pivot, a second angle reference; absent "
              "unless the section is given (`encoder: {}`: the defaults below)"});
}

}  // namespace gyrorig::sensors
