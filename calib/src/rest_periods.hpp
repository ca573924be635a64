#pragma once
// The rest periods as samples: where ZB and the noise levels are measured, and what the
// swing detection leaves out.
#include <Eigen/Core>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::calib {

struct RestSamples {
  std::vector<std::vector<Eigen::Index>> windows;  // one per rest period, in order
  // The windows without kernel_half samples at each end, where the filtered signals still
  // feel the swing; windows too short for that are dropped.
  std::vector<std::vector<Eigen::Index>> inner;
  std::vector<char> at_rest;  // per sample of the recording
};

// The windows without `margin` samples at each end; windows of 2 margin + 1 samples or
// fewer are dropped.
std::vector<std::vector<Eigen::Index>> shrink(const std::vector<std::vector<Eigen::Index>>& windows,
                                              Eigen::Index margin);

// Throws core::InputError without a rest period, for one of fewer than 10 samples, or when the
// filtered rate inside one exceeds half the swing threshold.
RestSamples rest_samples(const CalibrationInput& input, const Eigen::VectorXd& omega_dps,
                         Eigen::Index kernel_half, double min_rate_dps);

}  // namespace gyrorig::calib
