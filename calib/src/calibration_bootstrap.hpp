#pragma once
// The moving-block bootstrap of every scale method of one gyro channel at once, and the
// scale estimates with the uncertainties it gives.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "gyrorig/calib/pot_static.hpp"
#include "gyrorig/calib/scale_estimate.hpp"
#include "pot_slope_uncertainty.hpp"
#include "scale_methods.hpp"

namespace gyrorig::calib {

struct BootstrapInput {
  const std::string& channel;  // names the random stream
  const Swing& swing;
  const Eigen::VectorXd& omega_swing;  // the reference over the swing
  const Eigen::VectorXd& angle_deg;    // the whole recording, unfiltered
  const PotFit& pot;
  const PaperScale& paper;
  const SwingLineFits& lines;
  const HalfSwingFit& half;
  const PotSlopeUncertainty& pot_slope;
  double zero_bias_std_V;  // the paper's ZB error as the swing sees it
};

struct BootstrapScales {
  ScaleEstimate histogram_mode, least_squares, total_least_squares, integrated;
  Eigen::Index integrated_block_length = 0;  // in half swings
};

// `replicates` replicates from the stream derive_seed(seed, core::fnv1a64(channel)). Each also
// draws the pot slope error (every Kc scales with the slope) and, for the paper's method
// which takes ZB from the rest period, the ZB error.
BootstrapScales bootstrap_scales(const BootstrapInput& input, std::uint64_t seed, int replicates);

}  // namespace gyrorig::calib
