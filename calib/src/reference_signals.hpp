#pragma once
// Steps 1-4 of the paper: the pot calibration, the angle, its rate and the ZPLP, which every
// gyro channel is then compared against.
#include <Eigen/Core>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::calib {

struct ReferenceSignals {
  PotFit pot;
  Eigen::VectorXd angle_deg;  // step 2, unfiltered
  ZplpDesign zplp;
  Eigen::VectorXd omega_dps;           // steps 3-4: differentiated, then ZPLP-filtered
  Eigen::VectorXd angle_filtered_deg;  // for the turning points and the residual terms
  // taps - 1: how far the forward-backward kernel reaches, so how many samples next to an
  // end or a rest window's edge still feel what lies beyond it.
  Eigen::Index kernel_half = 0;
};

// Steps 1-2. Throws core::InputError without a pot calibration or when the pot never moved.
PotFit pot_calibration(const CalibrationInput& input, const CalibrationOptions& options);

// Steps 1-4 at the sample rate fs_Hz.
ReferenceSignals reference_signals(const CalibrationInput& input, const CalibrationOptions& options,
                                   double fs_Hz);

}  // namespace gyrorig::calib
