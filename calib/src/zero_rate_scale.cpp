#include "gyrorig/calib/zero_rate_scale.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "gyrorig/core/error.hpp"
#include "normal_equations.hpp"

namespace gyrorig::calib {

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
  z.cubic_V_per_dps3 = c_u / (peak * peak * peak);
  z.cubic_t_value = se_c_u > 0.0 ? c_u / se_c_u : 0.0;
  const double shift = c_u * beta / peak / slope_V_per_dps;  // relative, of the line's slope
  z.slope_shift_pct = 100.0 * shift;
  z.correction.factor = 1.0 - shift;
  z.correction.rel_std =
      std::abs(beta) * se_c_u / peak / std::abs(slope_V_per_dps) / std::abs(z.correction.factor);
  z.correction.min = z.correction.max = z.correction.factor;
  z.correction.what = "the cubic nonlinearity's zero-rate slope (nonlinearity)";
  return z;
}

}  // namespace gyrorig::calib
