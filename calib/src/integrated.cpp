#include "gyrorig/calib/integrated.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {

double turning_point_angle_deg(const Eigen::Ref<const Eigen::VectorXd>& a, Eigen::Index index,
                               Eigen::Index half_window) {
  const Eigen::Index lo = std::max<Eigen::Index>(0, index - half_window);
  const Eigen::Index hi = std::min<Eigen::Index>(a.size() - 1, index + half_window);
  if (hi - lo < 4) return a(index);
  // Normal equations of sum_k c_k u^k, k = 0..4, in u = (sample - index) / half_window.
  Eigen::Matrix<double, 5, 5> N = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> r = Eigen::Matrix<double, 5, 1>::Zero();
  const double inv = 1.0 / static_cast<double>(std::max<Eigen::Index>(1, half_window));
  for (Eigen::Index i = lo; i <= hi; ++i) {
    const double u = static_cast<double>(i - index) * inv;
    Eigen::Matrix<double, 5, 1> p;
    p << 1.0, u, u * u, u * u * u, u * u * u * u;
    N += p * p.transpose();
    r += p * a(i);
  }
  return N.ldlt().solve(r)(0);
}

std::vector<TurningPoint> align_to_zero_crossings(const std::vector<TurningPoint>& tps,
                                                  const Eigen::Ref<const Eigen::VectorXd>& rate,
                                                  Eigen::Index search) {
  std::vector<TurningPoint> out = tps;
  const Eigen::Index n = rate.size();
  for (auto& tp : out) {
    Eigen::Index best = -1;
    for (Eigen::Index off = 0; off <= search && best < 0; ++off) {
      for (const Eigen::Index i : {tp.index + off, tp.index - off}) {
        if (i < 1 || i >= n) continue;
        if ((rate(i - 1) > 0.0) != (rate(i) > 0.0)) {
          best = std::abs(rate(i)) < std::abs(rate(i - 1)) ? i : i - 1;
          break;
        }
      }
    }
    if (best >= 0) tp.index = best;
  }
  return out;
}

HalfSwings half_swings(const Eigen::Ref<const Eigen::VectorXd>& V, double zero_bias_V,
                       const Eigen::Ref<const Eigen::VectorXd>& angle_raw_deg,
                       const std::vector<TurningPoint>& tps, double sample_rate_Hz,
                       Eigen::Index half_window) {
  HalfSwings h;
  const auto m = static_cast<Eigen::Index>(tps.size()) - 1;
  if (m < 1) return h;
  h.integral_Vs.resize(m);
  h.delta_theta_deg.resize(m);
  h.duration_s.resize(m);
  const double dt = 1.0 / sample_rate_Hz;
  std::vector<double> angle(tps.size());
  for (std::size_t k = 0; k < tps.size(); ++k) {
    angle[k] = turning_point_angle_deg(angle_raw_deg, tps[k].index, half_window);
  }
  for (Eigen::Index k = 0; k < m; ++k) {
    const TurningPoint& a = tps[static_cast<std::size_t>(k)];
    const TurningPoint& b = tps[static_cast<std::size_t>(k + 1)];
    // Trapezoid rule on the sample grid between the samples nearest the turning points, with
    // the Euler-Maclaurin end correction -h^2/12 (f'(b) - f'(a)) (f' by central differences):
    // without it a sinusoid's integral is off by (w h)^2 / 12, 4e-5 for the paper's pendulum,
    // because the rate's curvature peaks at the turning points.
    double sum = 0.5 * ((V(a.index) - zero_bias_V) + (V(b.index) - zero_bias_V));
    for (Eigen::Index i = a.index + 1; i < b.index; ++i) sum += V(i) - zero_bias_V;
    const Eigen::Index n = V.size();
    if (a.index >= 1 && b.index + 1 < n) {
      sum -= ((V(b.index + 1) - V(b.index - 1)) - (V(a.index + 1) - V(a.index - 1))) / 24.0;
    }
    h.integral_Vs(k) = sum * dt;
    h.delta_theta_deg(k) =
        angle[static_cast<std::size_t>(k + 1)] - angle[static_cast<std::size_t>(k)];
    h.duration_s(k) = static_cast<double>(b.index - a.index) * dt;
  }
  return h;
}

IntegratedSums& IntegratedSums::operator+=(const IntegratedSums& o) {
  dd += o.dd;
  dT += o.dT;
  TT += o.TT;
  Id += o.Id;
  IT += o.IT;
  return *this;
}

IntegratedSums IntegratedSums::operator-(const IntegratedSums& o) const {
  return {dd - o.dd, dT - o.dT, TT - o.TT, Id - o.Id, IT - o.IT};
}

IntegratedSums integrated_sums(const HalfSwings& h, Eigen::Index begin, Eigen::Index end) {
  IntegratedSums s;
  for (Eigen::Index k = begin; k < end; ++k) {
    const double d = h.delta_theta_deg(k), T = h.duration_s(k), I = h.integral_Vs(k);
    s += IntegratedSums{d * d, d * T, T * T, I * d, I * T};
  }
  return s;
}

IntegratedFit solve_integrated(const IntegratedSums& s) {
  const double det = s.dd * s.TT - s.dT * s.dT;
  if (!(std::abs(det) > 0.0)) {
    throw core::InputError("the half swings do not determine the integrated fit");
  }
  IntegratedFit f;
  f.kc_V_per_dps = (s.Id * s.TT - s.IT * s.dT) / det;
  f.zero_bias_offset_V = (s.IT * s.dd - s.Id * s.dT) / det;
  return f;
}

IntegratedFit fit_integrated(const HalfSwings& h, Eigen::Index begin, Eigen::Index end) {
  if (end - begin < 2) throw core::InputError("fewer than 2 half swings for the integrated fit");
  return solve_integrated(integrated_sums(h, begin, end));
}

}  // namespace gyrorig::calib
