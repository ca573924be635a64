#pragma once
// Checks of a recording's clock and signals before calibration, with messages that name the
// recording, the line and the column, and what to do.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::pipeline {

// Increasing and uniform (each step within 5 % of the median step), at least 3 rows.
void check_time(const std::string& where, const std::vector<long>& line, const Eigen::VectorXd& t,
                const std::string& column);
void check_not_constant(const std::string& where, const Eigen::VectorXd& v,
                        const std::string& column, const std::string& what);
// At least 10 samples of the recording (named csv_name) inside the window.
void check_rest_period(const calib::TimeWindow& w, const Eigen::VectorXd& t_s,
                       const std::string& csv_name);

}  // namespace gyrorig::pipeline
