#pragma once
// What calibrate() refuses before it computes anything, each with a message saying what to
// fix.
#include <Eigen/Core>
#include <string>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::calib {

// Throws core::InputError naming the first sample of x that is not finite.
void require_finite(const Eigen::VectorXd& x, const std::string& what);

// Lengths, options and finiteness of the whole input; throws core::InputError.
void check_input(const CalibrationInput& input, const CalibrationOptions& options);

// A constant gyro is unplugged or the wrong column, not a gyro at rest: throws core::InputError.
void check_gyro_varies(const GyroSignal& gyro);

}  // namespace gyrorig::calib
