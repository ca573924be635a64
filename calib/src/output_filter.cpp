#include "gyrorig/calib/output_filter.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "gyrorig/core/error.hpp"
#include "message_format.hpp"

namespace gyrorig::calib {

OutputFilter estimate_output_filter(double delay_s, double damped_period_s) {
  if (!(std::isfinite(delay_s) && damped_period_s > 0.0 && std::isfinite(damped_period_s))) {
    throw core::InputError("the output filter needs a finite delay and a positive swing period");
  }
  OutputFilter f;
  f.delay_s = delay_s;
  f.swing_frequency_Hz = 1.0 / damped_period_s;
  const double phase = 2.0 * std::numbers::pi * f.swing_frequency_Hz * std::abs(delay_s);
  f.phase_deg = std::copysign(phase * 180.0 / std::numbers::pi, delay_s);
  if (phase == 0.0) return f;
  if (phase >= std::numbers::pi / 3.0) {
    throw core::InputError("the gyro lags the reference by " + num(f.phase_deg, "%.1f") +
                           " deg at the swing's " + num(f.swing_frequency_Hz, "%.3f") +
                           " Hz: a filter cornering that close to the swing leaves no scale "
                           "factor to calibrate (is the delay search range right?)");
  }
  const double t = std::tan(phase);
  f.corner_Hz_first_order = f.swing_frequency_Hz / t;
  // A second-order Butterworth's phase: tan(phase) = sqrt(2) x / (1 - x^2), x = f / corner.
  const double x = (std::sqrt(2.0 + 4.0 * t * t) - std::sqrt(2.0)) / (2.0 * t);
  f.corner_Hz_second_order = f.swing_frequency_Hz / x;
  // The filtered channel's gain lies in [cos(phase), 1]. On the gyro's side Kc reads low by
  // that gain, so Kc at DC = Kc / gain in [1, 1 / cos]; on the reference's side it reads high,
  // and the range is [cos, 1]. Uniform over the range: mean its middle, std width / sqrt(12).
  const double lo = delay_s > 0.0 ? 1.0 : std::cos(phase);
  const double hi = delay_s > 0.0 ? 1.0 / std::cos(phase) : 1.0;
  f.gain_correction_min = lo;
  f.gain_correction_max = hi;
  f.gain_correction = 0.5 * (lo + hi);
  f.gain_correction_rel_std = (hi - lo) / std::sqrt(12.0) / f.gain_correction;
  f.filtered_channel = delay_s > 0.0 ? "gyro" : "reference";
  return f;
}

ScaleCorrection dc_correction(const OutputFilter& filter) {
  return {filter.gain_correction, filter.gain_correction_rel_std, filter.gain_correction_min,
          filter.gain_correction_max, "the output filter's gain (uniform, output_filter)"};
}

}  // namespace gyrorig::calib
