#pragma once
// The integrated form's part of the bootstrap: its half swings' sums as prefix sums, so a
// replicate adds up blocks of them; the integrated Kc's influence on each swing sample, so the
// residual bootstrap draws it with the cubic; and the replicates corrected to zero rate.
#include <Eigen/Core>
#include <vector>

#include "calibration_bootstrap.hpp"
#include "gyrorig/calib/integrated.hpp"

namespace gyrorig::calib {

// The integrated form's sums as prefix sums over the half swings used, so a replicate adds
// up blocks of them.
struct HalfSwingBlocks {
  std::vector<IntegratedSums> prefix;
  std::vector<IntegratedSums> cubic_prefix;  // the same of ZeroRateBend::cubes, with a bend
  Eigen::Index count = 0, block_length = 0;
};

// P[k] = the sums of half swings [k0, k0 + k): k1 - k0 + 1 entries.
std::vector<IntegratedSums> half_swing_prefix(const HalfSwings& h, Eigen::Index k0,
                                              Eigen::Index k1);
// The fit's half swings as blocks, their length from the residuals' autocorrelation.
HalfSwingBlocks half_swing_blocks(const HalfSwingFit& h);

// The integrated Kc's change per volt added to each swing sample (with a bend).
Eigen::VectorXd integrated_influence(const BootstrapInput& in);

// The integrated form's replicates: its Kc from the half-swing blocks and their pot factors;
// with a bend also its error and c_u's as the residual draws them, and each replicate's own
// beta (deg^2/s^2) of the cubes' blocks (empty: not drawn).
struct IntegratedDraws {
  std::vector<double> kc, pot, residual, cubic, beta_dps2;
};

// Each kc replaced by the replicate of the corrected (zero-rate) Kc times its pot factor;
// without a bend, by kc times the pot factor.
void integrated_with_bend(const ZeroRateBend* bend, double kc_int, IntegratedDraws& draws);

}  // namespace gyrorig::calib
