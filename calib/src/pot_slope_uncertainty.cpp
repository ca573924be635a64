#include "pot_slope_uncertainty.hpp"

#include <cmath>

namespace gyrorig::calib {

using Eigen::Index;
using Eigen::VectorXd;

VectorXd local_slope_gradient(const PotFit& pot, const std::vector<double>& theta,
                              const std::vector<double>& w) {
  const Index m = pot.coefficients.size();
  VectorXd g = VectorXd::Zero(m);
  double sw = 0.0;
  for (std::size_t i = 0; i < theta.size(); ++i) {
    double p = 1.0;  // theta^(k-1)
    for (Index k = 1; k < m; ++k) {
      g(k) += w[i] * static_cast<double>(k) * p;
      p *= theta[i];
    }
    sw += w[i];
  }
  return sw > 0.0 ? VectorXd(g / sw) : g;
}

VectorXd secant_slope_gradient(const PotFit& pot, const VectorXd& angle_deg,
                               const HalfSwingFit& half) {
  const Index m = pot.coefficients.size();
  VectorXd grad = VectorXd::Zero(m);
  double swt = 0.0;
  for (Index k = half.begin; k < half.end; ++k) {
    const double a = angle_deg(half.ends[static_cast<std::size_t>(k)].index);
    const double b = angle_deg(half.ends[static_cast<std::size_t>(k + 1)].index);
    const double wk = (b - a) * (b - a);
    for (Index j = 1; j < m; ++j) {
      grad(j) += wk * (std::pow(b, static_cast<double>(j)) - std::pow(a, static_cast<double>(j))) /
                 (b - a);
    }
    swt += wk;
  }
  return grad / swt;
}

PotSlopeUncertainty pot_slope_uncertainty(const PotFit& pot, const VectorXd& angle_deg,
                                          const VectorXd& omega_dps, const Swing& sw,
                                          const std::vector<Index>& pointwise_index,
                                          const HalfSwingFit& half, double given_rel_std) {
  PotSlopeUncertainty u;
  if (!pot.from_table) {
    u.swing = u.pointwise = u.half_swings = given_rel_std;
    return u;
  }
  std::vector<double> th, w;
  for (Index i = sw.begin; i < sw.end; ++i) {
    th.push_back(angle_deg(i));
    w.push_back(omega_dps(i) * omega_dps(i));
  }
  u.swing = pot_slope_rel_std(pot, local_slope_gradient(pot, th, w));
  th.clear();
  w.clear();
  for (Index i : pointwise_index) {
    th.push_back(angle_deg(i));
    w.push_back(1.0);
  }
  u.pointwise = pot_slope_rel_std(pot, local_slope_gradient(pot, th, w));
  u.half_swings = pot_slope_rel_std(pot, secant_slope_gradient(pot, angle_deg, half));
  return u;
}

}  // namespace gyrorig::calib
