#include "input_units.hpp"

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/fields.hpp"
#include "gyrorig/core/input_limits.hpp"

namespace gyrorig::pipeline::detail {

using core::InputError;

// Seconds per unit of the time column; a count of ticks needs the tick, and a tick given for
// a column in s, ms or us would be ignored, so both mistakes are refused.
double time_scale(const io::InputMapping& m) {
  const std::string unit = m.time_unit.value_or("s");
  if (unit == "ticks") {
    if (!m.tick_s) {
      throw InputError(
          "--time-unit ticks: give the logger's tick with --tick-s (mapping file: "
          "time.tick_s)");
    }
    return *m.tick_s;
  }
  if (m.tick_s) {
    throw InputError("--tick-s " + core::format_number(*m.tick_s) + ": the time column is in " +
                     unit + ", not in ticks (give --time-unit ticks, or drop the tick)");
  }
  if (unit == "s") return 1.0;
  if (unit == "ms") return 1e-3;
  if (unit == "us") return 1e-6;
  throw InputError("--time-unit: time unit '" + unit + "' is not s, ms, us or ticks");
}

namespace {

// A digital gyro logged beside an analog pot: the gyro's deg/s are taken as they are, the
// pot's units must be said (a file cannot show whether its column is in V or in counts).
void read_gyro_units(const io::InputMapping& m, Adc& a) {
  const std::string units = m.units.value_or("V");
  if (units != "dps") {
    if (m.pot_units) {
      throw InputError("--pot-units " + *m.pot_units + " (mapping: pot.units): only with --units " +
                       "dps; otherwise --units is the pot's and the gyros' units alike");
    }
    if (m.gyro_lsb_dps) {
      throw InputError(
          "--gyro-lsb-dps (mapping: datasheet.lsb_dps): a digital gyro's step, only with "
          "--units dps; an analog gyro's step is the ADC's");
    }
    a.units = units;
    return;
  }
  if (!m.pot_units) {
    throw InputError(
        "--units dps: the gyros are a digital gyro's deg/s, but the pot is analog: say its "
        "units with --pot-units V or counts (mapping: pot.units)");
  }
  if (m.nominal_scale_V_per_dps || m.nominal_zero_rate_V) {
    throw InputError(
        "--units dps: a digital gyro's nominal scale is 1 (deg/s)/(deg/s) by its definition and "
        "its zero rate is in deg/s; drop --nominal-scale-V-per-dps and --nominal-zero-rate-V "
        "(mapping: datasheet)");
  }
  for (const auto& g : m.gyros) {
    if (g.nominal_scale_V_per_dps || g.nominal_zero_rate_V) {
      throw InputError("--units dps: gyro " + core::excerpt(g.name) +
                       ": drop nominal_scale_V_per_dps and nominal_zero_rate_V (a digital "
                       "gyro's nominal scale is 1 (deg/s)/(deg/s) by its definition)");
    }
  }
  a.units = *m.pot_units;
  a.gyro_units = "dps";
  a.gyro_lsb_dps = m.gyro_lsb_dps.value_or(0.0);
}

}  // namespace

Adc adc_of(const io::InputMapping& m, const io::RecordingMeta& meta) {
  Adc a;
  read_gyro_units(m, a);
  if (a.units != "V" && a.units != "counts") {
    throw InputError("units " + core::excerpt(a.units) + ": give V, counts or dps");
  }
  const std::optional<int> bits = m.adc_bits ? m.adc_bits : meta.bits;
  const std::optional<double> vref = m.adc_vref_V ? m.adc_vref_V : meta.vref_V;
  if (bits && vref) {
    if (*bits < 1 || *bits > 32 || !(*vref > 0.0)) {
      throw InputError("ADC: bits must be 1..32 and vref_V positive");
    }
    a.volts_per_count = *vref / std::ldexp(1.0, *bits);
  }
  const bool counts = a.units == "counts";
  if (counts && !(a.volts_per_count > 0.0)) {
    throw InputError(
        "units counts needs the ADC: give --adc-bits N and --adc-vref-V V (or adc bits and "
        "vref_V in the mapping file or recording.json)");
  }
  a.lsb_V = counts ? a.volts_per_count : meta.lsb_V.value_or(a.volts_per_count);
  a.to_V = counts ? a.volts_per_count : 1.0;
  // Half a step inside the end codes: code 0 and code 2^bits - 1 (the logger's V: input_min_V
  // + code lsb_V).
  if (counts) {
    a.clip_low_V = 0.5 * a.volts_per_count;
    a.clip_high_V = (std::ldexp(1.0, *bits) - 1.5) * a.volts_per_count;
  } else if (meta.input_min_V && meta.input_max_V && a.lsb_V > 0.0) {
    a.clip_low_V = *meta.input_min_V + 0.5 * a.lsb_V;
    a.clip_high_V = *meta.input_max_V - 1.5 * a.lsb_V;
  }
  return a;
}

calib::GyroDatasheet datasheet_of(const io::GyroColumn& g, const io::RecordingMeta& meta,
                                  const io::InputMapping& m) {
  calib::GyroDatasheet sheet;
  for (const auto& c : meta.channels) {
    if (c.column == g.column) sheet = c.sheet;
  }
  auto pick = [](double& dst, const std::optional<double>& own, const std::optional<double>& dflt) {
    if (own) {
      dst = *own;
    } else if (std::isnan(dst) && dflt) {
      dst = *dflt;
    }
  };
  pick(sheet.nominal_scale_V_per_dps, g.nominal_scale_V_per_dps, m.nominal_scale_V_per_dps);
  pick(sheet.scale_tolerance_pct, g.scale_tolerance_pct, m.scale_tolerance_pct);
  pick(sheet.nominal_zero_rate_V, g.nominal_zero_rate_V, m.nominal_zero_rate_V);
  pick(sheet.full_scale_dps, g.full_scale_dps, std::nullopt);
  if (g.part) {
    sheet.part = *g.part;
  } else if (sheet.part.empty() && m.part) {
    sheet.part = *m.part;
  }
  if (m.units.value_or("V") == "dps") {
    // Its output is deg/s by its definition; a zero rate in V would be no digital gyro's.
    sheet.nominal_scale_V_per_dps = 1.0;
    sheet.nominal_zero_rate_V = std::nan("");
  }
  return sheet;
}

}  // namespace gyrorig::pipeline::detail
