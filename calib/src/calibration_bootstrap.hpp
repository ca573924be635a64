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

// The cubic bend, when every Kc is corrected to zero rate: Kc0 = K - g c_u with each method's
// own g (V/(deg/s) per volt of c_u: the line's beta_u / peak, the half swings'
// beta_dps2 / peak^3). Each replicate then draws c_u with K from the same samples, so the
// interval carries their correlation (cubic_blocks.hpp).
struct ZeroRateBend {
  double c_u_V = 0.0, peak_dps = 1.0, g_line = 0.0, g_integrated = 0.0;
  // The integrated form's half swings with omega^3 in place of V (half_swing_cubes): a block of
  // large early half swings bends its replicate more than one of small late ones, a scatter
  // of the resampling, not of the noise, which each replicate's own beta takes out.
  const HalfSwings* cubes = nullptr;
};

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
  // The rest ZB's standard error, for the histogram. Not the swing's bias distance from ZB
  // too: every Kc(t) the replicates recount already holds that departure, and drawn again as
  // one offset it moved the + and - half swings' Kc(t) apart and the grouped mode by its local
  // slope, which the seeds do not show (the rig's swing sits 75 uV below its rest on every
  // seed; with it drawn the mode's SE was 2.5 times its spread over 400 seeds against an exact
  // reference, 1.16 without; docs/calibrate.md, "The histogram's interval").
  double zero_bias_std_V;
  const ZeroRateBend* bend = nullptr;  // null: every Kc is the line's slope over this swing
};

// With a bend, least squares, Deming and the integrated form carry the correction's
// uncertainty in their own: their value is still uncorrected, their standard error that of the
// corrected Kc divided by the correction's factor, so the correction applied afterwards must
// add no uncertainty of its own (calibrate.cpp).
struct BootstrapScales {
  ScaleEstimate histogram_mode, least_squares, total_least_squares, integrated;
  Eigen::Index integrated_block_length = 0;  // in half swings
  double bend_line_rel_std = 0.0;  // the bend's share of least squares' (sd of g c_u* / Kc0)
};

// `replicates` replicates from the stream derive_seed(seed, core::fnv1a64(channel)). Each also
// draws the pot slope error (every Kc scales with the slope) and, for the paper's method
// which takes ZB from the rest period, the ZB error.
BootstrapScales bootstrap_scales(const BootstrapInput& input, std::uint64_t seed, int replicates);

}  // namespace gyrorig::calib
