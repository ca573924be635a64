#pragma once
// The gyro's output filter as the recording shows it, and the scale factor corrected to DC.
//
// A low-pass filter at the gyro's output (its built-in filter, the board's capacitor) delays
// the swing by its phase and shrinks it by its gain, and every estimator of Kc sees the gain
// at the swing's frequency instead of 1. The delay is measured (delay.hpp); the gain is not:
// at the swing's frequency, far below any corner worth having, filters of different shapes
// with the same phase differ in gain (a single pole loses 1 - cos(phase), a second-order
// Butterworth nearly nothing). So, assuming only that the filter does not peak (assumed:
// Q at most 1/sqrt(2), true of RC and Butterworth stages), the gain lies between the single
// pole's cos(phase) and 1. Kc is corrected to the middle of that range, its standard error
// carries the range as a uniform distribution, and its 95 % interval is the union of the
// fit's intervals over the range: it covers as often as the fit's own whichever filter of
// the family the gyro has, the single pole at the range's end included.
#include <string>

#include "gyrorig/calib/scale_correction.hpp"

namespace gyrorig::calib {

struct OutputFilter {
  double delay_s = 0.0;             // measured lag of the gyro behind the reference
  double swing_frequency_Hz = 0.0;  // where the gain is taken: 1 / damped period
  double phase_deg = 0.0;           // 360 f delay: what the filter does to the swing
  // The corner that gives this phase for a first-order filter and for a second-order
  // Butterworth (0 when the delay is 0: no filter seen). A negative delay puts the filter on
  // the reference's side (the pot's stage), and the corners are the reference's.
  double corner_Hz_first_order = 0.0;
  double corner_Hz_second_order = 0.0;
  // Kc at DC = measured Kc * gain_correction, with this relative standard uncertainty; the
  // correction lies in [gain_correction_min, gain_correction_max].
  double gain_correction = 1.0;
  double gain_correction_rel_std = 0.0;
  double gain_correction_min = 1.0, gain_correction_max = 1.0;
  std::string filtered_channel = "none";  // "gyro", "reference" or "none"
};

// The filter from the delay and the swing's damped period. Throws core::InputError when the
// phase is 60 degrees or more (a corner near the swing: no scale factor to speak of).
OutputFilter estimate_output_filter(double delay_s, double damped_period_s);

// The gain correction as a uniform range over [gain_correction_min, gain_correction_max].
ScaleCorrection dc_correction(const OutputFilter& filter);

}  // namespace gyrorig::calib
