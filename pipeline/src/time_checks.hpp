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
// The rate the time stamps give (in `unit`) is a logger's (io::domain::kSampleRateHz): a
// wrong unit (ms for s) otherwise showed only as a filter too long for the signal.
void check_time_unit(const std::string& where, const Eigen::VectorXd& t_s,
                     const std::string& column, const std::string& unit);
void check_not_constant(const std::string& where, const Eigen::VectorXd& v,
                        const std::string& column, const std::string& what);
// At least 10 samples of the recording (named csv_name) inside the window.
void check_rest_period(const calib::TimeWindow& w, const Eigen::VectorXd& t_s,
                       const std::string& csv_name);

// Every value a voltage a logger can read (io::domain::kLoggerVoltageV): a pot voltage of
// 1e300 was reported as a swing too small.
void check_voltages(const std::string& where, const std::vector<long>& line,
                    const Eigen::VectorXd& v, const std::string& column);
// Every value a digital gyro's rate (finite, within ±1e6 deg/s).
void check_digital_rates(const std::string& where, const std::vector<long>& line,
                         const Eigen::VectorXd& v, const std::string& column);
// The ADC's end codes [low_V, high_V] (NaN: unknown): a sample on either end was clipped, and
// a clipped swing is not the pendulum's motion (it was reported as "the second-order model
// needs 0 <= zeta < 1").
void check_not_clipped(const std::string& where, const std::vector<long>& line,
                       const Eigen::VectorXd& v, const std::string& column, double low_V,
                       double high_V);
// The release (named by `source`) inside the recording's time span.
void check_release(double release_t_s, const Eigen::VectorXd& t_s, const std::string& source,
                   const std::string& csv_name);

}  // namespace gyrorig::pipeline
