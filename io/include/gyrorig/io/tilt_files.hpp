#pragma once
// The accelerometer as the static reference: accel_six_position.csv (the pre-calibration's
// faces) written and read, and the in-memory tables the readers return (docs/formats.md).
#include <filesystem>
#include <string>

#include "gyrorig/calib/tilt_reference.hpp"
#include "gyrorig/sensors/accel_static.hpp"

namespace gyrorig::io {

// face,gravity_x_g,gravity_y_g,gravity_z_g,samples, then <channel>_V,<channel>_std_V per
// logged accelerometer axis: one row per face, the nominal gravity along one board axis.
std::string accel_six_position_csv(const sensors::AccelStatic& a);
calib::SixPositionTable read_accel_six_position_csv(const std::filesystem::path& file);
// The table as the reader would return it from accel_six_position_csv(a)'s text.
calib::SixPositionTable six_position_table(const sensors::AccelStatic& a);
// The holds' accelerometer columns as read_pot_static_csv returns them (lines from 2).
calib::AccelHolds accel_holds(const sensors::AccelStatic& a);

}  // namespace gyrorig::io
