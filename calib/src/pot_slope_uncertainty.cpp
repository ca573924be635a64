#include "pot_slope_uncertainty.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "normal_equations.hpp"

namespace gyrorig::calib {

using Eigen::Index;
using Eigen::VectorXd;

VectorXd weighted_slope_gradient(const PotFit& pot, const std::vector<double>& theta,
                                 const std::vector<double>& w) {
  const Index m = pot.coefficients.size();
  VectorXd g = VectorXd::Zero(m);
  for (std::size_t i = 0; i < theta.size(); ++i) {
    double p = 1.0;  // theta^(k-1)
    for (Index k = 1; k < m; ++k) {
      g(k) += w[i] * static_cast<double>(k) * p;
      p *= theta[i];
    }
  }
  return g;
}

VectorXd local_slope_gradient(const PotFit& pot, const std::vector<double>& theta,
                              const std::vector<double>& w) {
  double sw = 0.0;
  for (const double x : w) sw += x;
  const VectorXd g = weighted_slope_gradient(pot, theta, w);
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

namespace {

// The cubic V = a + b u + C u^3 over the swing (u = omega / peak) as its hat rows: sample i's
// weight on b is X_i . vb, on C is X_i . vc. peak 0: fewer than 4 samples or no motion.
struct CubicHat {
  double peak = 0.0;
  Eigen::MatrixXd X;
  VectorXd vb, vc;
};

CubicHat cubic_hat(const VectorXd& omega_dps, const Swing& sw) {
  CubicHat h;
  const Index n = sw.end - sw.begin;
  if (n < 4) return h;
  for (Index i = sw.begin; i < sw.end; ++i) h.peak = std::max(h.peak, std::abs(omega_dps(i)));
  if (h.peak == 0.0) return h;
  h.X.resize(n, 3);
  h.X.col(0).setOnes();
  h.X.col(1) = omega_dps.segment(sw.begin, n) / h.peak;
  h.X.col(2) = h.X.col(1).array().cube().matrix();
  const Eigen::LDLT<Eigen::MatrixXd> G(gram(h.X));
  h.vb = G.solve(Eigen::Vector3d::UnitY());
  h.vc = G.solve(Eigen::Vector3d::UnitZ());
  return h;
}

}  // namespace

PotSlopeUncertainty zero_rate_pot_slope_uncertainty(const PotFit& pot, const VectorXd& angle_deg,
                                                    const VectorXd& omega_dps, const Swing& sw,
                                                    const std::vector<Index>& pointwise_index,
                                                    const HalfSwingFit& half, double given_rel_std,
                                                    const ZeroRateWeights& z) {
  PotSlopeUncertainty u;
  if (!pot.from_table) {
    u.swing = u.pointwise = u.half_swings = given_rel_std;
    return u;
  }
  const CubicHat h = cubic_hat(omega_dps, sw);
  if (h.peak == 0.0) return u;
  const Eigen::MatrixXd& X = h.X;
  const VectorXd &vb = h.vb, &vc = h.vc;
  const double peak = h.peak;
  const Index n = X.rows();
  std::vector<double> th(static_cast<std::size_t>(n)), wb(th.size()), wc(th.size());
  for (Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    th[k] = angle_deg(sw.begin + i);
    wb[k] = X(i, 1) * X.row(i).dot(vb);
    wc[k] = X(i, 1) * X.row(i).dot(vc);
  }
  const VectorXd g_c = weighted_slope_gradient(pot, th, wc);
  u.swing = pot_slope_rel_std(pot, weighted_slope_gradient(pot, th, wb));
  u.half_swings = pot_slope_rel_std(pot, secant_slope_gradient(pot, angle_deg, half) -
                                             z.beta_integrated_dps2 / (peak * peak) * g_c);
  std::vector<double> th_pw, w_pw(pointwise_index.size(), 1.0);
  for (Index i : pointwise_index) th_pw.push_back(angle_deg(i));
  u.pointwise = pot_slope_rel_std(
      pot, local_slope_gradient(pot, th_pw, w_pw) - z.histogram_mean_w2_dps2 / (peak * peak) * g_c);
  return u;
}

double pot_bend_shape_rel_std(const PotFit& pot, const VectorXd& angle_deg,
                              const VectorXd& omega_dps, const Swing& sw,
                              double cubic_over_linear_per_dps2) {
  const Index m = pot.coefficients.size();
  if (!pot.from_table || pot.coefficient_covariance.rows() != m) return 0.0;
  const CubicHat h = cubic_hat(omega_dps, sw);
  const double r = cubic_over_linear_per_dps2 * h.peak * h.peak;  // C / b
  if (h.peak == 0.0 || r == 0.0 || !std::isfinite(r)) return 0.0;
  VectorXd grad = VectorXd::Zero(m);
  for (Index i = 0; i < h.X.rows(); ++i) {
    const double u = h.X(i, 1), u3 = h.X(i, 2), hb = h.X.row(i).dot(h.vb),
                 hc = h.X.row(i).dot(h.vc);
    const double w = -hc * u / r - 3.0 * hc * u3 + 3.0 * hb * u + 9.0 * r * hb * u3;
    const double th = angle_deg(sw.begin + i);
    double slope = 0.0, p = 1.0;  // p'(theta) and theta^(k-1)
    VectorXd dslope = VectorXd::Zero(m);
    for (Index k = 1; k < m; ++k) {
      dslope(k) = static_cast<double>(k) * p;
      slope += pot.coefficients(k) * dslope(k);
      p *= th;
    }
    if (slope != 0.0) grad += (w / slope) * dslope;
  }
  const double var = grad.dot(pot.coefficient_covariance * grad);
  return var > 0.0 ? std::sqrt(var) : 0.0;
}

}  // namespace gyrorig::calib
