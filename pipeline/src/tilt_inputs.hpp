#pragma once
// The static calibration's reference from the recording's own files: recording.json's
// pot_static_reference says whose angles the pot table is fitted against; for the
// accelerometer, pot_static.csv's two accelerometer columns and accel_six_position.csv give
// each hold's in-plane gravity angle (calib/tilt_reference.hpp).
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/pot_static.hpp"
#include "gyrorig/calib/tilt_reference.hpp"
#include "gyrorig/calib/zero_bias.hpp"
#include "gyrorig/io/recording_files.hpp"

namespace gyrorig::pipeline {

// Sets table.reference and, for accelerometer or both, the reference angles and their
// common errors. Throws core::InputError naming the file, line and key: the accelerometer
// named but its columns or the pre-calibration absent, a column recording.json does not
// describe, no calibrated gyro to orient the swing plane by, or the tilt's own faults.
void apply_static_reference(calib::PotStaticTable& table, const io::RecordingMeta* meta,
                            const std::string& meta_name,
                            const std::optional<calib::SixPositionTable>& six,
                            const std::string& six_where);

// Each six-position column's noise correlation time (SixPositionTable::tau_samples), from the
// recording's own samples of that column at rest: a length-weighted mean over the rest periods
// of calib::integrated_autocorrelation_time, as the zero bias pools it. 1 for a column the
// recording does not log.
std::vector<double> rest_correlation_times(const std::vector<std::string>& columns,
                                           const std::map<std::string, Eigen::VectorXd>& recorded,
                                           const Eigen::VectorXd& t_s,
                                           const std::vector<calib::TimeWindow>& rest);

}  // namespace gyrorig::pipeline
