#include "gyrorig/calib/zero_rate_scale.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "gyrorig/core/error.hpp"
#include "normal_equations.hpp"

namespace gyrorig::calib {

namespace {

// In u = omega / peak: c_u the cubic's coefficient, beta_u the slope of u^3 on u.
ScaleCorrection correction_in_u(double c_u, double se_c_u, double beta_u, double peak,
                                double slope_V_per_dps) {
  const double shift = c_u * beta_u / peak / slope_V_per_dps;  // relative, of the slope
  ScaleCorrection c;
  c.factor = 1.0 - shift;
  c.rel_std = std::abs(beta_u) * se_c_u / peak / std::abs(slope_V_per_dps) / std::abs(c.factor);
  c.min = c.max = c.factor;
  c.what = "the cubic nonlinearity's zero-rate slope (nonlinearity)";
  return c;
}

}  // namespace

ZeroRateScale zero_rate_scale(const Eigen::VectorXd& omega_dps, const Eigen::VectorXd& V,
                              double slope_V_per_dps, Eigen::Index hac_lags) {
  const Eigen::Index n = omega_dps.size();
  const double peak = n > 0 ? omega_dps.cwiseAbs().maxCoeff() : 0.0;
  if (n < 10 || V.size() != n || !(peak > 0.0) || !(slope_V_per_dps != 0.0)) {
    throw core::InputError("the zero-rate scale needs a swing of 10 samples or more");
  }
  // In u = omega / peak the normal equations are well scaled (u and u^3 within [-1, 1]).
  Eigen::MatrixXd X(n, 3);
  X.col(0).setOnes();
  X.col(1) = omega_dps / peak;
  X.col(2) = X.col(1).array().cube().matrix();
  const Eigen::Matrix3d XtX = gram(X);
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(XtX);
  const Eigen::Vector3d b = ldlt.solve(cross(X, V));
  // c's variance by Newey-West (Bartlett weights over hac_lags): the residual is coloured
  // (the ZPLP, the differentiated pot), and what matters is its spectrum where u^3 has
  // power (the swing's frequency and its third harmonic), not at DC, so no single
  // autocorrelation time serves. h_i = (row 3 of (X'X)^-1) x_i e_i sums to c's error.
  const Eigen::Vector3d a = ldlt.solve(Eigen::Vector3d::UnitZ());
  const Eigen::VectorXd h = ((X * a).array() * (V - X * b).array()).matrix();
  const Eigen::Index lags = std::clamp<Eigen::Index>(hac_lags, 0, n / 2);
  double var_c = h.squaredNorm();
  for (Eigen::Index l = 1; l <= lags; ++l) {
    const double w = 1.0 - static_cast<double>(l) / static_cast<double>(lags + 1);
    var_c += 2.0 * w * h.head(n - l).dot(h.tail(n - l));
  }
  // The straight line's slope is the cubic fit's plus c times beta, the slope of u^3 on u
  // (the omitted-variable identity, exact over the same samples).
  const Eigen::VectorXd u = X.col(1), u3 = X.col(2);
  const Eigen::VectorXd du = (u.array() - u.mean()).matrix();
  const double beta = du.dot(u3) / du.squaredNorm();
  const double c_u = b(2), se_c_u = std::sqrt(std::max(0.0, var_c));
  ZeroRateScale z;
  z.peak_rate_dps = peak;
  z.cubic_u_V = c_u;
  z.cubic_u_std_error_V = se_c_u;
  z.beta_u = beta;
  z.cubic_V_per_dps3 = c_u / (peak * peak * peak);
  z.cubic_std_error_V_per_dps3 = se_c_u / (peak * peak * peak);
  z.cubic_t_value = se_c_u > 0.0 ? c_u / se_c_u : 0.0;
  z.correction = correction_in_u(c_u, se_c_u, beta, peak, slope_V_per_dps);
  z.slope_shift_pct = 100.0 * (c_u * beta / peak / slope_V_per_dps);
  return z;
}

ScaleCorrection bend_correction(const ZeroRateScale& z, double beta_dps2, double slope_V_per_dps) {
  if (!(slope_V_per_dps != 0.0) || !(z.peak_rate_dps > 0.0)) return ScaleCorrection{};
  return correction_in_u(z.cubic_u_V, z.cubic_u_std_error_V,
                         beta_dps2 / (z.peak_rate_dps * z.peak_rate_dps), z.peak_rate_dps,
                         slope_V_per_dps);
}

Eigen::VectorXd without_bend(const Eigen::VectorXd& V, const Eigen::VectorXd& omega_dps,
                             const ZeroRateScale& z) {
  return (V.array() - z.cubic_V_per_dps3 * omega_dps.array().cube()).matrix();
}

}  // namespace gyrorig::calib
