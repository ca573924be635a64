#pragma once
// The calibration options a sweep may vary, under `calibrate.` (calib::CalibrationOptions):
// cutoff_Hz, stop_Hz, attenuation_dB, min_rate_dps, pot_order, bootstrap_replicates,
// max_delay_s, compensate_delay, zero_rate_scale. The seed is not one of them: a case's calibration
// seed comes from the case (engine.hpp).
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::sweep {

inline constexpr const char* kCalibratePrefix = "calibrate.";

// The option names, in calib::CalibrationOptions' order.
const std::vector<std::string>& calibration_option_names();

// Sets option `name` (without the prefix) from its text. Throws core::InputError (no place:
// the caller adds it) for an unknown name or a value out of the option's range.
void set_calibration_option(calib::CalibrationOptions& options, const std::string& name,
                            const std::string& text);

}  // namespace gyrorig::sweep
