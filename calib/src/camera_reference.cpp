#include "gyrorig/calib/camera_reference.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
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

// Normal equations N b = r of I = Kc dtheta + e T.
struct NormalEquations {
  Eigen::Matrix2d N = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
};

NormalEquations normal_equations(const Intervals& iv) {
  NormalEquations ne;
  for (std::size_t k = 0; k < iv.I.size(); ++k) {
    const Eigen::Vector2d x(iv.D[k], iv.T[k]);
    ne.N += x * x.transpose();
    ne.r += x * iv.I[k];
  }
  // No swing: the dtheta column is (nearly) parallel to T, i.e. a constant rate or rest.
  const Eigen::Matrix2d& N = ne.N;
  const double corr2 = N(0, 1) * N(0, 1) / (N(0, 0) * N(1, 1));
  if (!(N(0, 0) > 0.0) || !(corr2 < 1.0 - 1e-6)) {
    throw core::InputError(
        "camera reference: the tracked frames show no swing (angle changes "
        "are all zero or of one constant rate)");
  }
  return ne;
}

struct CorrectedFit {
  Eigen::Vector2d b;     // Kc, e
  Eigen::Matrix2d Ninv;  // of the corrected normal matrix
  Eigen::VectorXd res;   // residuals of the last step
  double a_opt = 0.0, q = 0.0;
};

// The angle noise s_n of the fixes adds 2 s_n^2 to every dtheta_j^2 and so biases Kc low by
// 2 s_n^2 / mean(dtheta^2) (errors in variables); N is corrected by the s_n^2 = a / Kc^2 its
// residuals show, iterated to a fixed point (a handful of steps: the correction is small).
CorrectedFit corrected_fit(const Intervals& iv, const NormalEquations& ne) {
  const auto n = static_cast<Eigen::Index>(iv.I.size());
  const auto nd = static_cast<double>(n);
  double t_mean = 0.0;
  for (const double x : iv.T) t_mean += x / nd;
  CorrectedFit f;
  f.b = ne.N.ldlt().solve(ne.r);
  f.Ninv = ne.N.inverse();
  f.res.resize(n);
  for (int iter = 0; iter < 4; ++iter) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      f.res(j) = iv.I[k] - f.b(0) * iv.D[k] - f.b(1) * iv.T[k];
    }
    // E r_j r_j+1 = -a, E r_j^2 = q T_j + 2 a (see the header); the mean square corrected for
    // the two fitted parameters.
    double g1 = 0.0;
    for (Eigen::Index j = 0; j + 1 < n; ++j) g1 += f.res(j) * f.res(j + 1);
    g1 /= nd - 1.0;
    const double ms = f.res.squaredNorm() / (nd - 2.0);
    f.a_opt = std::max(0.0, -g1);
    f.q = std::max(0.0, ms - 2.0 * f.a_opt) / t_mean;
    Eigen::Matrix2d Nc = ne.N;
    Nc(0, 0) -= 2.0 * nd * f.a_opt / (f.b(0) * f.b(0));
    if (!(Nc(0, 0) * Nc(1, 1) - Nc(0, 1) * Nc(0, 1) > 0.0)) {
      throw core::InputError(
          "camera reference: the optical angle noise is as large as the angle "
          "changes between frames; a larger swing or fewer frames per second");
    }
    f.Ninv = Nc.inverse();
    f.b = f.Ninv * ne.r;
  }
  return f;
}

// X' Omega X with Omega the tridiagonal covariance of the residuals (see the header).
Eigen::Matrix2d sandwich_middle(const Intervals& iv, double q, double a_opt) {
  const auto n = static_cast<Eigen::Index>(iv.I.size());
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const Eigen::Vector2d x(iv.D[k], iv.T[k]);
    S += (q * iv.T[k] + 2.0 * a_opt) * x * x.transpose();
    if (j + 1 < n) {
      const Eigen::Vector2d x1(iv.D[k + 1], iv.T[k + 1]);
      S -= a_opt * (x * x1.transpose() + x1 * x.transpose());
    }
  }
  return S;
}

}  // namespace

CameraScale camera_scale(const CameraReferenceInput& in) {
  check_camera_input(in);
  // Sample i saw the motion of t_i - delay.
  const Eigen::VectorXd tg = in.gyro_t_s.array() - in.delay_s;
  const Eigen::VectorXd v = in.gyro_V.array() - in.zero_bias_V;
  const Antiderivative F(tg, v);

  CameraScale out;
  const Intervals iv = frame_intervals(in, tg, F, out);
  const auto n = static_cast<Eigen::Index>(iv.I.size());
  const auto nd = static_cast<double>(n);
  const CorrectedFit f = corrected_fit(iv, normal_equations(iv));
  out.residual_rms_Vs = std::sqrt(f.res.squaredNorm() / nd);
  out.gyro_noise_V2s = f.q;
  out.optical_noise_Vs = std::sqrt(f.a_opt);
  const Eigen::Matrix2d cov = f.Ninv * sandwich_middle(iv, f.q, f.a_opt) * f.Ninv;
  // Residual errors that persist over several frames (a tracker's angle error that moves
  // with the marker's sub-pixel position, a gyro error that follows the rate) are neither
  // part: their positive autocorrelation scales the variance by tau (>= 1, Geyer's rule,
  // negative correlation taken as white so the structure above is not counted twice).
  out.tau_intervals = integrated_autocorrelation_time(f.res, std::min<Eigen::Index>(n / 4, 100));
  const double se = std::sqrt(std::max(0.0, cov(0, 0)) * out.tau_intervals);
  out.kc_V_per_dps =
      t_estimate(f.b(0), se, std::max(1.0, nd / out.tau_intervals - 2.0),
                 "integrated form between frames, errors-in-variables corrected; sandwich SE of "
                 "the shared-endpoint noise, times sqrt(tau)");
  out.zero_bias_offset_V = f.b(1);
  return out;
}

}  // namespace gyrorig::calib
