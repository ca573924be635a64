#pragma once
// The units of a logger's columns: seconds per time unit, and the ADC that turns counts into
// volts, and the datasheet a gyro is judged by (private to pipeline/; shared by the pendulum's and
// the rate table's readers).
#include <cmath>
#include <string>

#include "gyrorig/io/mapping_file.hpp"
#include "gyrorig/io/recording_files.hpp"

namespace gyrorig::pipeline::detail {

// Seconds per unit of the time column (--time-unit, --tick-s). Throws core::InputError.
double time_scale(const io::InputMapping& m);

// The recording's units and the ADC that turns counts into volts.
struct Adc {
  std::string units = "V";  // the pot's (and an analog gyro's): V or counts
  // "V": the gyros are read like the pot; "dps": a digital gyro's own deg/s, taken as they are.
  std::string gyro_units = "V";
  double gyro_lsb_dps = 0.0;  // with "dps": its output step (0: unknown)
  double volts_per_count = 0.0;
  double lsb_V = 0.0;  // the quantisation step of the signals, in volts (0: unknown)
  double to_V = 1.0;
  // The ADC's bottom and top codes in volts (NaN: unknown); a sample on either was clipped.
  double clip_low_V = std::nan(""), clip_high_V = std::nan("");
};

// Throws core::InputError for counts without the ADC, for units dps without the pot's own
// units, and for a pot's units or a digital gyro's step given where they mean nothing.
Adc adc_of(const io::InputMapping& m, const io::RecordingMeta& meta);

// Datasheet: the gyro's own entry, then recording.json's channel, then the mapping's defaults.
calib::GyroDatasheet datasheet_of(const io::GyroColumn& g, const io::RecordingMeta& meta,
                                  const io::InputMapping& m);

}  // namespace gyrorig::pipeline::detail
