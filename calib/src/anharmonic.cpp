#include "gyrorig/calib/anharmonic.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/special_functions/ellint_1.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "gyrorig/calib/stats.hpp"
#include "message_format.hpp"
#include "swing_losses.hpp"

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

// The turning amplitudes A_0 .. A_m (rad) at the crossings from the m spans d (rad):
// (d_{j-1} + d_j) / 4 inside, extrapolated linearly at the two ends.
VectorXd turning_amplitudes_rad(const VectorXd& d) {
  const Index m = d.size();
  if (m == 0) return VectorXd::Zero(1);  // no half swing: no amplitude, so no valid model
  VectorXd A(m + 1);
  for (Index j = 0; j <= m; ++j) {
    if (m < 2) {
      A(j) = 0.5 * d(std::min(j, m - 1));
    } else {
      A(j) = j == 0   ? 0.25 * (3.0 * d(0) - d(1))
             : j == m ? 0.25 * (3.0 * d(m - 1) - d(m - 2))
                      : 0.25 * (d(j - 1) + d(j));
    }
  }
  return A;
}

// The model's crossing times for parameters p = (t_0, ln Kc, ln w0, b [deg/s]), each half
// period lengthened by the losses' delta (all zero: the undamped one). The offset b moves
// crossing j by b / (w0^2 sin A_j) at its own turning amplitude, late where the half swing
// before it ran with b: exact to first order in b, where twice b at the half swing's mean
// amplitude was off by (pi zeta)^2 of the shift (0.3 zeta^2 of Kc at 1 deg/s).
VectorXd predicted_crossings(const GyroHalfSwings& h, const VectorXd& observed_T,
                             const Eigen::Vector4d& p, const Eigen::Vector3d& losses, bool* valid) {
  const Index m = h.integral_Vs.size();
  const double kc = std::exp(p(1)), w0 = std::exp(p(2)), b = p(3);
  VectorXd t(m + 1), span_rad(m);
  *valid = true;
  for (Index k = 0; k < m; ++k) {
    const double s = h.integral_Vs(k) >= 0.0 ? 1.0 : -1.0;
    span_rad(k) = s * (h.integral_Vs(k) / kc - b * observed_T(k)) * kRadPerDeg;
    if (!(span_rad(k) > 0.0 && span_rad(k) < 1.9 * kPi)) {
      *valid = false;
      return t;
    }
  }
  const VectorXd turn = turning_amplitudes_rad(span_rad);
  if (!(turn.minCoeff() > 0.0)) {
    *valid = false;
    return t;
  }
  const double shift = b * kRadPerDeg / (w0 * w0);
  double sum = p(0);
  for (Index j = 0; j <= m; ++j) {
    if (j > 0) {
      const double a = 0.5 * span_rad(j - 1);
      sum += pendulum_half_period_s(a, w0) * (1.0 + half_period_loss_factor(a, losses));
    }
    const double before =
        j > 0 ? (h.integral_Vs(j - 1) >= 0.0 ? 1.0 : -1.0) : (h.integral_Vs(0) >= 0.0 ? -1.0 : 1.0);
    t(j) = sum + before * shift / std::sin(turn(j));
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
bool gauss_newton(const GyroHalfSwings& h, const VectorXd& T, const Eigen::Vector3d& losses,
                  Eigen::Vector4d& p, Eigen::MatrixXd& J, VectorXd& r) {
  const Index n = h.crossing_t_s.size();
  J.resize(n, 4);
  const Eigen::Vector4d step(1e-6, 1e-7, 1e-7, 1e-6);
  for (int iteration = 0; iteration < 50; ++iteration) {
    bool ok = true;
    r = h.crossing_t_s - predicted_crossings(h, T, p, losses, &ok);
    if (!ok) return false;
    for (int c = 0; c < 4; ++c) {
      Eigen::Vector4d hi = p, lo = p;
      hi(c) += step(c);
      lo(c) -= step(c);
      bool ok_hi = true, ok_lo = true;
      J.col(c) = (predicted_crossings(h, T, hi, losses, &ok_hi) -
                  predicted_crossings(h, T, lo, losses, &ok_lo)) /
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
      const VectorXd r_try = h.crossing_t_s - predicted_crossings(h, T, p + dp, losses, &ok_try);
      if (ok_try && r_try.squaredNorm() <= ssr) break;
      if (halving == 40) return true;
      dp *= 0.5;
    }
    p += dp;
    if (std::abs(dp(1)) < 1e-8 && std::abs(dp(2)) < 1e-9) {
      r = h.crossing_t_s - predicted_crossings(h, T, p, losses, &ok);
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

namespace {

// The spans |I_k / Kc - b T_k| in rad: the peak-to-peak angles the losses are fitted to.
// Between the crossings, which V - zero makes where the rate is -b: short of the turning
// points' by b^2 / (2 w0^2 sin A) at each end, 1e-3 of a 5 deg swing's at b = 1 deg/s (theta_f
// +1.4 %, c_q +2.7 %, Kc -0.4 zeta^2 at zeta = 0.002), 1e-5 at the 0.1 deg/s the pipeline's
// swings run off their rest's zero. Not modelled: with it the crossings' fit depended on the
// last bit of sin() (glibc's FMA and SSE2 variants differ), and calibration.json's bytes with
// the CPU.
VectorXd spans_rad(const GyroHalfSwings& h, const VectorXd& T, const Eigen::Vector4d& p) {
  return kRadPerDeg * (h.integral_Vs.array() / std::exp(p(1)) - p(3) * T.array()).abs();
}

// d(crossing j) / d theta_f of the filter's lag at the Coulomb kink, kink_lag_s / sin A_j.
// NaN where a turning amplitude is not positive.
VectorXd kink_lag_per_rad(const VectorXd& d, double kink_lag_s) {
  const VectorXd A = turning_amplitudes_rad(d);
  return A.unaryExpr([&](double a) {
    return a > 0.0 ? kink_lag_s / std::sin(a) : std::numeric_limits<double>::quiet_NaN();
  });
}

// The losses' share of ln Kc: their covariance through dp / dL = (J'J)^-1 J' d(t_pred -
// t_obs) / dL, the refit's linearised response (delta is quadratic in the losses, so the
// central differences are exact to rounding; the observed crossings move with theta_f by
// the kink's lag).
double losses_rel_std(const GyroHalfSwings& h, const VectorXd& T, const Eigen::Vector4d& p,
                      const Eigen::MatrixXd& J, const SwingLosses& l, const VectorXd& lag) {
  const Eigen::Vector3d at(l.zeta, l.coulomb_rad, l.drag_per_rad);
  Eigen::MatrixXd F(J.rows(), 3);
  for (int c = 0; c < 3; ++c) {
    Eigen::Vector3d hi = at, lo = at;
    hi(c) += 1e-4;
    lo(c) -= 1e-4;
    bool ok_hi = true, ok_lo = true;
    F.col(c) =
        (predicted_crossings(h, T, p, hi, &ok_hi) - predicted_crossings(h, T, p, lo, &ok_lo)) /
        2e-4;
    if (!ok_hi || !ok_lo) return std::numeric_limits<double>::quiet_NaN();
  }
  F.col(1) += lag;
  const Eigen::RowVector3d g = J.colPivHouseholderQr().solve(F).row(1);
  return std::sqrt(std::max(0.0, (g * l.covariance * g.transpose())(0, 0)));
}

// The second pass: the losses from the first fit's spans, the filter's lag at each Coulomb
// kink taken off the crossings, and the fit again with each half period lengthened by the
// losses. False (h, T, p, J, r untouched) when they cannot be had.
bool refit_with_losses(GyroHalfSwings& h, VectorXd& T, Eigen::Vector4d& p, Eigen::MatrixXd& J,
                       VectorXd& r, AnharmonicFit& out) {
  const VectorXd d = spans_rad(h, T, p);
  const SwingLosses l = fit_swing_losses(d);
  if (!l.estimated) {
    out.losses_absent_reason =
        "the spans' decay gave no estimate of the losses (fewer than 7 half swings, a swing "
        "past 90 deg, or no three independent loss shapes)";
    return false;
  }
  const Eigen::Vector3d losses(l.zeta, l.coulomb_rad, l.drag_per_rad);
  const VectorXd lag = kink_lag_per_rad(d, h.kink_lag_s);
  GyroHalfSwings h2 = h;
  h2.crossing_t_s -= l.coulomb_rad * lag;
  const Index m = h.integral_Vs.size();
  const VectorXd T2 = h2.crossing_t_s.tail(m) - h2.crossing_t_s.head(m);
  Eigen::Vector4d p2 = p;
  Eigen::MatrixXd J2;
  VectorXd r2;
  if (!lag.allFinite() || !gauss_newton(h2, T2, losses, p2, J2, r2)) {
    out.losses_absent_reason = "the fit with the losses did not converge";
    return false;
  }
  const double rel_std = losses_rel_std(h2, T2, p2, J2, l, lag);
  if (!std::isfinite(rel_std)) {
    out.losses_absent_reason = "the losses' share of Kc could not be computed";
    return false;
  }
  out.losses_corrected = true;
  out.loss_zeta = l.zeta;
  out.loss_zeta_std_error = std::sqrt(l.covariance(0, 0));
  out.loss_coulomb_deg = l.coulomb_rad / kRadPerDeg;
  out.loss_coulomb_std_error_deg = std::sqrt(l.covariance(1, 1)) / kRadPerDeg;
  out.loss_drag_per_rad = l.drag_per_rad;
  out.loss_drag_std_error_per_rad = std::sqrt(l.covariance(2, 2));
  out.losses_shift_rel = std::exp(p2(1) - p(1)) - 1.0;
  out.losses_rel_std = rel_std;
  h = std::move(h2);
  T = T2;
  p = p2;
  J = std::move(J2);
  r = std::move(r2);
  return true;
}

// Why the fitted swing gives no Kc, or "" when it does.
std::string absent_reason(const AnharmonicFit& f, const AnharmonicOptions& o) {
  if (f.amplitude_max_deg < o.min_largest_amplitude_deg) {
    return "the largest swing, " + num(f.amplitude_max_deg, "%.1f") + " deg, is below " +
           num(o.min_largest_amplitude_deg, "%.1f") +
           " deg: too little change of the period with amplitude";
  }
  if (!(f.dof > 1.0)) return "too few independent crossings for an uncertainty";
  if (!(f.kc_std_error_V_per_dps < o.max_rel_std_error * f.kc_V_per_dps)) {
    return "its standard error is " +
           num(100.0 * f.kc_std_error_V_per_dps / f.kc_V_per_dps, "%.2g") + " % of Kc, above " +
           num(100.0 * o.max_rel_std_error, "%.2g") + " %";
  }
  return "";
}

}  // namespace

AnharmonicFit fit_anharmonic(const GyroHalfSwings& observed, const AnharmonicOptions& o) {
  GyroHalfSwings h = observed;
  AnharmonicFit out;
  const Index m = h.integral_Vs.size();
  out.half_swings = m;
  if (m < o.min_half_swings) {
    out.absent_reason = "only " + std::to_string(m) + " half swings (" +
                        std::to_string(o.min_half_swings) + " needed)";
    return out;
  }
  VectorXd T = h.crossing_t_s.tail(m) - h.crossing_t_s.head(m);
  Eigen::Vector4d p;
  if (!initial_guess(h, T, p, out.absent_reason)) return out;
  Eigen::MatrixXd J;
  VectorXd r;
  if (!gauss_newton(h, T, Eigen::Vector3d::Zero(), p, J, r)) {
    out.absent_reason = "the period-amplitude fit did not converge";
    return out;
  }
  if (o.correct_losses) refit_with_losses(h, T, p, J, r, out);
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
  out.kc_std_error_V_per_dps =
      out.kc_V_per_dps * std::hypot(std::sqrt(cov(1, 1)), out.losses_rel_std);
  out.omega0_std_error_rad_s = out.omega0_rad_s * std::sqrt(cov(2, 2));
  const VectorXd span_deg = spans_rad(h, T, p) / kRadPerDeg;
  out.amplitude_min_deg = 0.5 * span_deg.minCoeff();
  out.amplitude_max_deg = 0.5 * span_deg.maxCoeff();
  out.absent_reason = absent_reason(out, o);
  out.estimated = out.absent_reason.empty();
  return out;
}

}  // namespace gyrorig::calib
