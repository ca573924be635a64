#include "gyrorig/calib/anharmonic.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/special_functions/ellint_1.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "gyrorig/calib/stats.hpp"
#include "message_format.hpp"

namespace gyrorig::calib {

using Eigen::Index;
using Eigen::VectorXd;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;

// Integral over [u0, u1] (in samples, u0 <= u1) of f's linear interpolant with its curvature
// term: on the interval [i, i + 1] the interpolant exceeds f by (f'' / 2) s (1 - s) h^2.
double interpolated_integral(const Eigen::Ref<const VectorXd>& f, double u0, double u1) {
  const Index n = f.size();
  const auto second_difference = [&](Index i) {
    if (i < 1 || i + 1 >= n) return 0.0;
    return f(i - 1) - 2.0 * f(i) + f(i + 1);
  };
  double sum = 0.0;
  for (auto i = static_cast<Index>(std::floor(u0)); static_cast<double>(i) < u1; ++i) {
    if (i < 0 || i + 1 >= n) continue;
    const double a = std::max(u0 - static_cast<double>(i), 0.0);
    const double b = std::min(u1 - static_cast<double>(i), 1.0);
    if (!(b > a)) continue;
    const double slope = f(i + 1) - f(i);
    sum += f(i) * (b - a) + 0.5 * slope * (b * b - a * a);
    const double d2 = 0.5 * (second_difference(i) + second_difference(i + 1));
    const auto w = [](double s) { return s * s / 2.0 - s * s * s / 3.0; };
    sum -= 0.5 * d2 * (w(b) - w(a));
  }
  return sum;
}

// The model's crossing times for parameters p = (t_0, ln Kc, ln w0, b [deg/s]).
VectorXd predicted_crossings(const GyroHalfSwings& h, const VectorXd& observed_T,
                             const Eigen::Vector4d& p, bool* valid) {
  const Index m = h.integral_Vs.size();
  const double kc = std::exp(p(1)), w0 = std::exp(p(2)), b = p(3);
  VectorXd t(m + 1);
  t(0) = p(0);
  *valid = true;
  for (Index k = 0; k < m; ++k) {
    const double s = h.integral_Vs(k) >= 0.0 ? 1.0 : -1.0;
    const double span_deg = s * (h.integral_Vs(k) / kc - b * observed_T(k));
    const double a = 0.5 * span_deg * kRadPerDeg;
    if (!(a > 0.0 && a < 0.95 * kPi)) {
      *valid = false;
      return t;
    }
    const double shift = s * 2.0 * b * kRadPerDeg / (w0 * w0 * std::sin(a));
    t(k + 1) = t(k) + pendulum_half_period_s(a, w0) + shift;
  }
  return t;
}

// Starting values from T = T0 (1 + A^2 / 16) with A = I / (2 Kc): a line of T on I^2.
bool initial_guess(const GyroHalfSwings& h, const VectorXd& T, Eigen::Vector4d& p,
                   std::string& why) {
  const VectorXd x = h.integral_Vs.array().square().matrix();
  const double mx = x.mean(), my = T.mean();
  const double sxx = (x.array() - mx).square().sum();
  const double sxy = ((x.array() - mx) * (T.array() - my)).sum();
  const double c = sxy / sxx, a = my - c * mx;
  if (!(sxx > 0.0) || !(c > 0.0) || !(a > 0.0)) {
    why = "the half period does not grow with the gyro's integrated amplitude";
    return false;
  }
  p << h.crossing_t_s(0), std::log(kRadPerDeg * std::sqrt(a / (64.0 * c))), std::log(kPi / a), 0.0;
  return true;
}

// Gauss-Newton on the crossing times, central-difference Jacobian, steps halved until the
// residual falls; false when it fails.
bool gauss_newton(const GyroHalfSwings& h, const VectorXd& T, Eigen::Vector4d& p,
                  Eigen::MatrixXd& J, VectorXd& r) {
  const Index n = h.crossing_t_s.size();
  J.resize(n, 4);
  const Eigen::Vector4d step(1e-6, 1e-7, 1e-7, 1e-6);
  for (int iteration = 0; iteration < 50; ++iteration) {
    bool ok = true;
    r = h.crossing_t_s - predicted_crossings(h, T, p, &ok);
    if (!ok) return false;
    for (int c = 0; c < 4; ++c) {
      Eigen::Vector4d hi = p, lo = p;
      hi(c) += step(c);
      lo(c) -= step(c);
      bool ok_hi = true, ok_lo = true;
      J.col(c) = (predicted_crossings(h, T, hi, &ok_hi) - predicted_crossings(h, T, lo, &ok_lo)) /
                 (2.0 * step(c));
      if (!ok_hi || !ok_lo) return false;
    }
    Eigen::Vector4d dp = J.colPivHouseholderQr().solve(r);
    if (!dp.allFinite()) return false;
    // Halved while it leaves the model's domain (a Kc that makes some swing past 171 deg) or
    // raises the squared residual: a far start on a small swing overshoots otherwise.
    // When no fraction of the step lowers it, p is the minimum to rounding.
    const double ssr = r.squaredNorm();
    for (int halving = 0;; ++halving) {
      bool ok_try = true;
      const VectorXd r_try = h.crossing_t_s - predicted_crossings(h, T, p + dp, &ok_try);
      if (ok_try && r_try.squaredNorm() <= ssr) break;
      if (halving == 40) return true;
      dp *= 0.5;
    }
    p += dp;
    if (std::abs(dp(1)) < 1e-8 && std::abs(dp(2)) < 1e-9) {
      r = h.crossing_t_s - predicted_crossings(h, T, p, &ok);
      return ok;
    }
  }
  return false;
}

}  // namespace

VectorXd without_output_bend(const VectorXd& V, double zero_V, double beta_per_V2) {
  return V.unaryExpr([&](double v) {
    const double u = v - zero_V, bu2 = beta_per_V2 * u * u;
    return zero_V + u * (1.0 - bu2 + 3.0 * bu2 * bu2);
  });
}

double pendulum_half_period_s(double amplitude_rad, double omega0_rad_s) {
  return 2.0 * boost::math::ellint_1(std::sin(0.5 * amplitude_rad)) / omega0_rad_s;
}

GyroHalfSwings gyro_half_swings(const Eigen::Ref<const VectorXd>& V_raw,
                                const Eigen::Ref<const VectorXd>& V_filtered, double zero_V,
                                double hysteresis_V, double t0_s, double fs_Hz, Index begin,
                                Index end) {
  const VectorXd x = V_filtered.array() - zero_V;
  const VectorXd f = V_raw.array() - zero_V;
  begin = std::max<Index>(begin, 1);
  end = std::min<Index>(end, x.size());
  std::vector<double> crossings;  // fractional sample positions
  int state = 0;
  Index last_sign_change = -1;
  for (Index i = begin; i < end; ++i) {
    if ((x(i - 1) > 0.0) != (x(i) > 0.0)) last_sign_change = i;
    const int now = x(i) > hysteresis_V ? 1 : (x(i) < -hysteresis_V ? -1 : 0);
    if (now == 0 || now == state) continue;
    if (state != 0 && last_sign_change > begin) {
      const Index j = last_sign_change;
      crossings.push_back(static_cast<double>(j - 1) + x(j - 1) / (x(j - 1) - x(j)));
    }
    state = now;
  }
  GyroHalfSwings h;
  const auto m = static_cast<Index>(crossings.size());
  h.crossing_t_s.resize(m);
  for (Index j = 0; j < m; ++j) {
    h.crossing_t_s(j) = t0_s + crossings[static_cast<std::size_t>(j)] / fs_Hz;
  }
  h.integral_Vs.resize(std::max<Index>(m - 1, 0));
  for (Index k = 0; k + 1 < m; ++k) {
    h.integral_Vs(k) = interpolated_integral(f, crossings[static_cast<std::size_t>(k)],
                                             crossings[static_cast<std::size_t>(k + 1)]) /
                       fs_Hz;
  }
  return h;
}

AnharmonicFit fit_anharmonic(const GyroHalfSwings& h, const AnharmonicOptions& o) {
  AnharmonicFit out;
  const Index m = h.integral_Vs.size();
  out.half_swings = m;
  if (m < o.min_half_swings) {
    out.absent_reason = "only " + std::to_string(m) + " half swings (" +
                        std::to_string(o.min_half_swings) + " needed)";
    return out;
  }
  const VectorXd T = h.crossing_t_s.tail(m) - h.crossing_t_s.head(m);
  Eigen::Vector4d p;
  if (!initial_guess(h, T, p, out.absent_reason)) return out;
  Eigen::MatrixXd J;
  VectorXd r;
  if (!gauss_newton(h, T, p, J, r)) {
    out.absent_reason = "the period-amplitude fit did not converge";
    return out;
  }
  const Index n = r.size();
  out.kc_V_per_dps = std::exp(p(1));
  out.omega0_rad_s = std::exp(p(2));
  out.rate_offset_dps = p(3);
  out.residual_rms_s = std::sqrt(r.squaredNorm() / static_cast<double>(n));
  out.tau_crossings = integrated_autocorrelation_time(r, n / 4);
  out.dof = static_cast<double>(n) / out.tau_crossings - 4.0;
  const double sigma2 = r.squaredNorm() / static_cast<double>(n - 4);
  const Eigen::Matrix4d cov =
      (J.transpose() * J).inverse() * sigma2 * out.tau_crossings;  // 4 x 4, well scaled
  out.kc_std_error_V_per_dps = out.kc_V_per_dps * std::sqrt(cov(1, 1));
  out.omega0_std_error_rad_s = out.omega0_rad_s * std::sqrt(cov(2, 2));
  const VectorXd span_deg =
      (h.integral_Vs.array() / out.kc_V_per_dps - out.rate_offset_dps * T.array()).abs();
  out.amplitude_min_deg = 0.5 * span_deg.minCoeff();
  out.amplitude_max_deg = 0.5 * span_deg.maxCoeff();
  if (out.amplitude_max_deg < o.min_largest_amplitude_deg) {
    out.absent_reason = "the largest swing, " + num(out.amplitude_max_deg, "%.1f") +
                        " deg, is below " + num(o.min_largest_amplitude_deg, "%.1f") +
                        " deg: too little change of the period with amplitude";
  } else if (!(out.dof > 1.0)) {
    out.absent_reason = "too few independent crossings for an uncertainty";
  } else if (!(out.kc_std_error_V_per_dps < o.max_rel_std_error * out.kc_V_per_dps)) {
    out.absent_reason = "its standard error is " +
                        num(100.0 * out.kc_std_error_V_per_dps / out.kc_V_per_dps, "%.2g") +
                        " % of Kc, above " + num(100.0 * o.max_rel_std_error, "%.2g") + " %";
  } else {
    out.estimated = true;
  }
  return out;
}

}  // namespace gyrorig::calib
