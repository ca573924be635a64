#pragma once
// The Cramer-Rao lower bound on Kc from one recording: the least spread any unbiased
// estimator of the line V = Kc omega + ZB can have, given the gyro's white noise and the
// reference rate profile the swing drove it through (docs/calibrate.md, "Cramer-Rao bound").
#include <Eigen/Core>

namespace gyrorig::calib {

struct CramerRaoBound {
  double kc_sd_V_per_dps = 0.0;  // sigma_V / sqrt(sum (omega_i - mean omega)^2)
  double kc_sd_rel = 0.0;        // the same over |Kc| (0 when Kc is 0)
  // The bound on the scale at zero rate: the Kc of V = Kc omega + c omega^3 + ZB, the model
  // the zero-rate Kc is fitted in, with c a nuisance. omega and omega^3 are about 0.9
  // correlated over a decaying swing, so this bound is about twice the line's. NaN for a
  // profile that cannot tell omega^3 from omega (two or three distinct rates).
  double zero_rate_kc_sd_V_per_dps = 0.0;
  double zero_rate_kc_sd_rel = 0.0;
  // Which of the two bounds the reported Kc's spread is to be read against (set by
  // calibrate: CalibrationOptions::zero_rate_scale).
  bool reported_at_zero_rate = false;
  double noise_V = 0.0;       // sigma_V: the raw gyro's white-noise standard deviation
  double rate_rms_dps = 0.0;  // sqrt(sum (omega_i - mean omega)^2 / n): the profile's spread
  Eigen::Index samples = 0;   // n, the samples of the fit window
};

// For V_i = Kc omega_i + ZB + e_i, e_i independent N(0, noise_V^2), omega_i known exactly:
// the Fisher information of (Kc, ZB) is [S_ww S_w; S_w n] / noise_V^2, whose inverse's Kc
// entry is noise_V^2 / sum (omega_i - mean omega)^2. It leaves out the reference's own noise
// (errors in variables), every systematic term (pot slope, bend, delay) and the noise's
// colour, so real estimators sit above it. The zero-rate bound is the (Kc, Kc) entry of the
// inverse of the same information for the regressors (omega, omega^3, 1). Throws
// core::InputError for fewer than 3 samples, a non-finite or negative noise, or a profile
// without spread.
CramerRaoBound cramer_rao_kc(const Eigen::Ref<const Eigen::VectorXd>& omega_dps, double noise_V,
                             double kc_V_per_dps);

}  // namespace gyrorig::calib
