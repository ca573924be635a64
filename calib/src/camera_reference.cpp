#include "gyrorig/calib/camera_reference.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gyrorig/calib/stats.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

// Running trapezoid integral of a piecewise-linear signal, so that each frame interval costs
// two binary searches instead of a pass over its samples.
class Antiderivative {
 public:
  Antiderivative(const Eigen::Ref<const Eigen::VectorXd>& t,
                 const Eigen::Ref<const Eigen::VectorXd>& y)
      : t_(t), y_(y), c_(Eigen::VectorXd::Zero(t.size())) {
    for (Eigen::Index i = 1; i < t.size(); ++i) {
      c_(i) = c_(i - 1) + 0.5 * (t(i) - t(i - 1)) * (y(i) + y(i - 1));
    }
  }
  // Integral from t(0) to x, t(0) <= x <= t(last).
  double at(double x) const {
    const auto* begin = t_.data();
    const auto* end = t_.data() + t_.size();
    Eigen::Index i = static_cast<Eigen::Index>(std::upper_bound(begin, end, x) - begin) - 1;
    i = std::clamp<Eigen::Index>(i, 0, t_.size() - 2);
    const double h = t_(i + 1) - t_(i);
    const double u = h > 0.0 ? (x - t_(i)) / h : 0.0;
    const double yx = y_(i) + u * (y_(i + 1) - y_(i));
    return c_(i) + 0.5 * (x - t_(i)) * (y_(i) + yx);
  }

 private:
  Eigen::VectorXd t_, y_, c_;
};

// The angle change of a pair of fixes, wrapped to (-180, 180]: the tracker's angle is an
// atan2 and a swing through the top would otherwise jump by 360.
double wrapped_delta_deg(double a, double b) {
  double d = std::remainder(b - a, 360.0);
  if (d <= -180.0) d += 360.0;
  return d;
}

}  // namespace

double integrate_linear(const Eigen::Ref<const Eigen::VectorXd>& t,
                        const Eigen::Ref<const Eigen::VectorXd>& y, double a, double b) {
  if (t.size() < 2 || t.size() != y.size()) {
    throw core::InputError("integrate_linear: need two or more samples, as many times as values");
  }
  if (!(a >= t(0) && b <= t(t.size() - 1) && a <= b)) {
    throw core::InputError("integrate_linear: interval outside the samples");
  }
  const Antiderivative F(t, y);
  return F.at(b) - F.at(a);
}

namespace {

void check_camera_input(const CameraReferenceInput& in) {
  const Eigen::Index nf = in.frame_t_s.size();
  const Eigen::Index ng = in.gyro_t_s.size();
  if (in.theta_deg.size() != nf) {
    throw core::InputError("camera reference: " + std::to_string(nf) + " frame times but " +
                           std::to_string(in.theta_deg.size()) + " angles");
  }
  if (in.gyro_V.size() != ng || ng < 2) {
    throw core::InputError(
        "camera reference: need two or more gyro samples, as many times as values");
  }
  if (!std::isfinite(in.zero_bias_V) || !std::isfinite(in.delay_s)) {
    throw core::InputError("camera reference: zero bias and delay must be finite");
  }
  for (Eigen::Index i = 1; i < nf; ++i) {
    if (!(in.frame_t_s(i) > in.frame_t_s(i - 1))) {
      throw core::InputError("camera reference: frame times must increase (frame " +
                             std::to_string(i) + ")");
    }
  }
}

// Between consecutive fixes inside the gyro record: the integral of V - ZB, the angle change
// and the duration.
struct Intervals {
  std::vector<double> I, D, T;
  std::vector<double> start_s, end_s;
  std::vector<double> J;  // the integral of omega^3, once the line has given omega
};

// Counts the frames used, rejected and outside into `out`.
Intervals frame_intervals(const CameraReferenceInput& in, const Eigen::VectorXd& tg,
                          const Antiderivative& F, CameraScale& out) {
  const Eigen::Index nf = in.frame_t_s.size(), ng = tg.size();
  Intervals iv;
  std::vector<char> used(static_cast<std::size_t>(nf), 0);
  Eigen::Index prev = -1;
  for (Eigen::Index i = 0; i < nf; ++i) {
    if (!std::isfinite(in.theta_deg(i))) {
      ++out.frames_rejected;
      continue;
    }
    if (in.frame_t_s(i) < tg(0) || in.frame_t_s(i) > tg(ng - 1)) {
      ++out.frames_outside;
      continue;
    }
    if (prev >= 0) {
      const double a = in.frame_t_s(prev), b = in.frame_t_s(i);
      iv.I.push_back(F.at(b) - F.at(a));
      iv.D.push_back(wrapped_delta_deg(in.theta_deg(prev), in.theta_deg(i)));
      iv.T.push_back(b - a);
      iv.start_s.push_back(a);
      iv.end_s.push_back(b);
      used[static_cast<std::size_t>(prev)] = used[static_cast<std::size_t>(i)] = 1;
    }
    prev = i;
  }
  const auto n = static_cast<Eigen::Index>(iv.I.size());
  if (n < 10) {
    throw core::InputError("camera reference: only " + std::to_string(n) +
                           " intervals between tracked frames inside the recording (need 10 or "
                           "more); check the frames cover the swing and the markers are visible");
  }
  out.intervals = n;
  out.frames_used = std::count(used.begin(), used.end(), 1);
  return iv;
}

// The fit's columns per interval: dtheta, T, and with the cubic J, the integral of omega^3.
Eigen::MatrixXd columns(const Intervals& iv, bool cubic) {
  const auto n = static_cast<Eigen::Index>(iv.I.size());
  Eigen::MatrixXd X(n, cubic ? 3 : 2);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    X(j, 0) = iv.D[k];
    X(j, 1) = iv.T[k];
    if (cubic) X(j, 2) = iv.J[k];
  }
  return X;
}

// No swing: the dtheta column is (nearly) parallel to T, i.e. a constant rate or rest.
void check_swing(const Eigen::MatrixXd& X) {
  const double dd = X.col(0).squaredNorm(), tt = X.col(1).squaredNorm(),
               dt = X.col(0).dot(X.col(1));
  if (!(dd > 0.0) || !(dt * dt / (dd * tt) < 1.0 - 1e-6)) {
    throw core::InputError(
        "camera reference: the tracked frames show no swing (angle changes "
        "are all zero or of one constant rate)");
  }
}

struct CorrectedFit {
  Eigen::VectorXd b;     // Kc, e (, c)
  Eigen::MatrixXd Ninv;  // of the corrected normal matrix
  Eigen::VectorXd res;   // residuals of the last step
  double a_opt = 0.0, q = 0.0;
};

// The angle noise s_n of the fixes adds 2 s_n^2 to every dtheta_j^2 and so biases Kc low by
// 2 s_n^2 / mean(dtheta^2) (errors in variables); N is corrected by the s_n^2 = a / Kc^2 its
// residuals show, iterated to a fixed point (a handful of steps: the correction is small).
CorrectedFit corrected_fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& I) {
  const Eigen::Index n = X.rows(), p = X.cols();
  const auto nd = static_cast<double>(n);
  const double t_mean = X.col(1).mean();
  const Eigen::MatrixXd N = X.transpose() * X;
  const Eigen::VectorXd r = X.transpose() * I;
  CorrectedFit f;
  f.b = N.ldlt().solve(r);
  f.Ninv = N.inverse();
  for (int iter = 0; iter < 4; ++iter) {
    f.res = I - X * f.b;
    // E r_j r_j+1 = -a, E r_j^2 = q T_j + 2 a (see the header); the mean square corrected for
    // the fitted parameters.
    const double g1 = f.res.head(n - 1).dot(f.res.tail(n - 1)) / (nd - 1.0);
    const double ms = f.res.squaredNorm() / (nd - static_cast<double>(p));
    f.a_opt = std::max(0.0, -g1);
    f.q = std::max(0.0, ms - 2.0 * f.a_opt) / t_mean;
    Eigen::MatrixXd Nc = N;
    Nc(0, 0) -= 2.0 * nd * f.a_opt / (f.b(0) * f.b(0));
    // Positive definite with room to spare, judged on the columns scaled to unit norm (their
    // units differ by orders): a third column the others nearly hold is refused too.
    const Eigen::VectorXd unit = N.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(unit.asDiagonal() * Nc * unit.asDiagonal());
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-9)) {
      throw core::InputError(
          "camera reference: the optical angle noise is as large as the angle "
          "changes between frames; a larger swing or fewer frames per second");
    }
    f.Ninv = Nc.inverse();
    f.b = f.Ninv * r;
  }
  return f;
}

// X' Omega X with Omega the tridiagonal covariance of the residuals (see the header).
Eigen::MatrixXd sandwich_middle(const Eigen::MatrixXd& X, double q, double a_opt) {
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(X.cols(), X.cols());
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::VectorXd x = X.row(j).transpose();
    S += (q * X(j, 1) + 2.0 * a_opt) * x * x.transpose();
    if (j + 1 < n) {
      const Eigen::VectorXd x1 = X.row(j + 1).transpose();
      S -= a_opt * (x * x1.transpose() + x1 * x.transpose());
    }
  }
  return S;
}

// Kc of one fit with its standard error's two parts.
struct ScaleFit {
  Estimate kc;
  double gyro_std = 0.0, optical_std = 0.0;
  CorrectedFit fit;
  double tau = 1.0;
};

ScaleFit scale_fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& I, const char* what) {
  ScaleFit s;
  s.fit = corrected_fit(X, I);
  const CorrectedFit& f = s.fit;
  const auto n = X.rows();
  const auto nd = static_cast<double>(n);
  const double gyro = (f.Ninv * sandwich_middle(X, f.q, 0.0) * f.Ninv)(0, 0);
  const double optical = (f.Ninv * sandwich_middle(X, 0.0, f.a_opt) * f.Ninv)(0, 0);
  // Residual errors that persist over several frames (a tracker's angle error that moves
  // with the marker's sub-pixel position, a gyro error that follows the rate) are neither
  // part: their positive autocorrelation scales the variance by tau (>= 1, Geyer's rule,
  // negative correlation taken as white so the structure above is not counted twice).
  s.tau = integrated_autocorrelation_time(f.res, std::min<Eigen::Index>(n / 4, 100));
  s.gyro_std = std::sqrt(std::max(0.0, gyro) * s.tau);
  s.optical_std = std::sqrt(std::max(0.0, optical) * s.tau);
  s.kc = t_estimate(f.b(0), std::hypot(s.gyro_std, s.optical_std),
                    std::max(1.0, nd / s.tau - static_cast<double>(X.cols())), what);
  return s;
}

}  // namespace

CameraScale camera_scale(const CameraReferenceInput& in) {
  check_camera_input(in);
  // Sample i saw the motion of t_i - delay.
  const Eigen::VectorXd tg = in.gyro_t_s.array() - in.delay_s;
  const Eigen::VectorXd v = in.gyro_V.array() - in.zero_bias_V;
  const Antiderivative F(tg, v);

  CameraScale out;
  Intervals iv = frame_intervals(in, tg, F, out);
  const Eigen::VectorXd I =
      Eigen::Map<const Eigen::VectorXd>(iv.I.data(), static_cast<Eigen::Index>(iv.I.size()));
  const Eigen::MatrixXd X = columns(iv, false);
  check_swing(X);
  const ScaleFit line = scale_fit(X, I,
                                  "integrated form between frames, errors-in-variables "
                                  "corrected; sandwich SE of the shared-endpoint noise, times "
                                  "sqrt(tau)");
  const CorrectedFit& f = line.fit;
  out.residual_rms_Vs = std::sqrt(f.res.squaredNorm() / static_cast<double>(X.rows()));
  out.gyro_noise_V2s = f.q;
  out.optical_noise_Vs = std::sqrt(f.a_opt);
  out.tau_intervals = line.tau;
  out.kc_V_per_dps = line.kc;
  out.kc_gyro_std_V_per_dps = line.gyro_std;
  out.kc_optical_std_V_per_dps = line.optical_std;
  out.zero_bias_offset_V = f.b(1);
  // The gyro's own rate from the line: its bend moves omega^3 by 3 c omega^5 / Kc, 0.4 % of a
  // 0.13 % correction on the paper's gyros.
  const Eigen::VectorXd omega = (v.array() - f.b(1)).matrix() / f.b(0);
  const Antiderivative F3(tg, omega.array().cube().matrix());
  for (std::size_t k = 0; k < iv.I.size(); ++k) {
    iv.J.push_back(F3.at(iv.end_s[k]) - F3.at(iv.start_s[k]));
  }
  // The line stands on its own: a swing whose omega^3 the corrected fit cannot tell from its
  // angle changes leaves the zero-rate numbers NaN (null in calibration.json), not the line
  // refused.
  try {
    const ScaleFit zero = scale_fit(columns(iv, true), I,
                                    "integrated form between frames with the gyro's cubic "
                                    "beside the line, errors-in-variables corrected; sandwich "
                                    "SE, times sqrt(tau)");
    out.zero_rate_kc_V_per_dps = zero.kc;
    out.zero_rate_kc_gyro_std_V_per_dps = zero.gyro_std;
    out.zero_rate_kc_optical_std_V_per_dps = zero.optical_std;
    out.cubic_V_per_dps3 = zero.fit.b(2);
  } catch (const core::InputError&) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.zero_rate_kc_gyro_std_V_per_dps = out.zero_rate_kc_optical_std_V_per_dps = nan;
    out.cubic_V_per_dps3 = nan;
  }
  return out;
}

}  // namespace gyrorig::calib
