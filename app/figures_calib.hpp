#pragma once
// The paper's Figures 3, 4 and 5 for one calibration, as PNG files (PLplot, cairo driver).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::app {

// Writes into dir: fig3_pot_static.png (the pot's static calibration and its regression
// line; only when a static table was given), and per gyro axis fig4_<name>.png (gyro output
// and the filtered pendulum speed over time) and fig5_<name>.png (Kc over time and its
// frequency distribution with the mode marked). Each file is written under a temporary name
// and renamed. PLplot is not thread-safe: calls are serialised. Returns the files written.
// output_unit: the gyros' ("V", or "dps" for a digital gyro's own deg/s).
std::vector<std::filesystem::path> write_calibration_figures(
    const std::filesystem::path& dir, const calib::CalibrationInput& input,
    const calib::CalibrationResult& result, const std::function<void(double)>& progress = {},
    const std::string& output_unit = "V");

}  // namespace gyrorig::app
