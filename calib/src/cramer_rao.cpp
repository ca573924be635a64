#include "gyrorig/calib/cramer_rao.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "gyrorig/core/error.hpp"
#include "normal_equations.hpp"

namespace gyrorig::calib {

CramerRaoBound cramer_rao_kc(const Eigen::Ref<const Eigen::VectorXd>& omega_dps, double noise_V,
                             double kc_V_per_dps) {
  const Eigen::Index n = omega_dps.size();
  if (n < 3) {
    throw core::InputError("the Cramer-Rao bound needs at least 3 samples, got " +
                           std::to_string(n));
  }
  if (!std::isfinite(noise_V) || noise_V < 0.0) {
    throw core::InputError("the Cramer-Rao bound needs a finite gyro noise of 0 V or more");
  }
  if (!omega_dps.allFinite()) {
    throw core::InputError("the Cramer-Rao bound's rate profile holds a non-finite sample");
  }
  const double mean = omega_dps.mean();
  const double s_ww = (omega_dps.array() - mean).square().sum();
  if (!(s_ww > 0.0)) {
    throw core::InputError("the Cramer-Rao bound's rate profile does not vary");
  }
  CramerRaoBound b;
  b.samples = n;
  b.noise_V = noise_V;
  b.rate_rms_dps = std::sqrt(s_ww / static_cast<double>(n));
  b.kc_sd_V_per_dps = noise_V / std::sqrt(s_ww);
  b.kc_sd_rel = kc_V_per_dps != 0.0 ? b.kc_sd_V_per_dps / std::abs(kc_V_per_dps) : 0.0;
  // In u = omega / peak the three regressors are of one size, and the 3 x 3 information is
  // well conditioned; the Kc of u is Kc peak.
  const double peak = omega_dps.cwiseAbs().maxCoeff();
  Eigen::MatrixXd X(n, 3);
  X.col(0) = omega_dps / peak;
  X.col(1) = X.col(0).array().cube().matrix();
  X.col(2).setOnes();
  const Eigen::Matrix3d info = gram(X);  // a fixed summation order, whatever the CPU's caches
  const Eigen::Matrix3d inv = info.inverse();
  // A profile of two or three rates only cannot tell omega^3 from omega: no bound (NaN).
  const bool separable = std::isfinite(inv(0, 0)) && inv(0, 0) > 0.0 &&
                         std::abs(info.determinant()) > 1e-12 * std::pow(info.norm(), 3);
  b.zero_rate_kc_sd_V_per_dps = separable ? noise_V * std::sqrt(inv(0, 0)) / peak : std::nan("");
  b.zero_rate_kc_sd_rel =
      kc_V_per_dps != 0.0 ? b.zero_rate_kc_sd_V_per_dps / std::abs(kc_V_per_dps) : 0.0;
  return b;
}

}  // namespace gyrorig::calib
