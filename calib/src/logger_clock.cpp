#include "gyrorig/calib/logger_clock.hpp"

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

using core::InputError;

// The pot between its samples: cubic Hermite with central-difference slopes (Catmull-Rom),
// one-sided at the ends, and its derivative in V/s. Valid on [t(0), t(n - 1)].
class PotCurve {
 public:
  PotCurve(const Eigen::VectorXd& t, const Eigen::VectorXd& v)
      : t0_(t(0)), h_((t(t.size() - 1) - t(0)) / static_cast<double>(t.size() - 1)), v_(v) {}
  double start() const { return t0_; }
  double end() const { return t0_ + h_ * static_cast<double>(v_.size() - 1); }
  bool inside(double t) const { return t >= start() && t <= end(); }

  // Value and slope at t (inside()).
  void at(double t, double& value, double& slope) const {
    const Eigen::Index n = v_.size();
    double x = (t - t0_) / h_;
    auto i = static_cast<Eigen::Index>(std::floor(x));
    i = std::clamp<Eigen::Index>(i, 0, n - 2);
    const double u = x - static_cast<double>(i);
    const double p0 = v_(i), p1 = v_(i + 1);
    const double m0 = i > 0 ? (p1 - v_(i - 1)) / 2.0 : p1 - p0;
    const double m1 = i + 2 < n ? (v_(i + 2) - p0) / 2.0 : p1 - p0;
    const double u2 = u * u, u3 = u2 * u;
    value = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 +
            (u3 - u2) * m1;
    slope = ((6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 +
             (3 * u2 - 2 * u) * m1) /
            h_;
  }

 private:
  double t0_, h_;
  const Eigen::VectorXd& v_;
};

struct Frames {
  std::vector<double> t;  // centred on t_mid
  std::vector<double> theta;
  double t_mid = 0.0;
};

// Mean square residual of theta on alpha + beta * pot(a + b t) over the frames inside the
// recording; infinite when fewer than `min_inside` are.
double affine_misfit(const Frames& f, const PotCurve& pot, double a, double b,
                     std::size_t min_inside) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < f.t.size(); ++k) {
    const double tau = a + b * f.t[k];
    if (!pot.inside(tau)) continue;
    double x = 0, dx = 0;
    pot.at(tau, x, dx);
    const double y = f.theta[k];
    n += 1;
    sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
  }
  if (n < static_cast<double>(min_inside)) return std::numeric_limits<double>::infinity();
  const double vxx = sxx - sx * sx / n, vxy = sxy - sx * sy / n, vyy = syy - sy * sy / n;
  if (!(vxx > 0)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, vyy - vxy * vxy / vxx) / n;
}

struct Start {
  double a = 0.0, b = 1.0;
};

// The best grid point: offsets 10 ms apart (a hundredth of a fast swing's period) over every
// placement of the frames inside the recording, rates apart by what moves the frames' ends
// 0.1 s against each other (inside Gauss-Newton's basin of a quarter period).
Start grid_start(const Frames& f, const PotCurve& pot) {
  const double span = f.t.back() - f.t.front();
  const double rate_step = span > 0 ? std::min(kMaxClockError, 0.1 / span) : kMaxClockError;
  const auto rate_steps = static_cast<int>(std::ceil(kMaxClockError / rate_step));
  const std::size_t min_inside = std::max<std::size_t>(20, (f.t.size() * 4) / 5);
  Start best;
  double best_misfit = std::numeric_limits<double>::infinity();
  for (int j = -rate_steps; j <= rate_steps; ++j) {
    const double b = 1.0 + j * rate_step;
    const double lo = pot.start() - b * f.t.front(), hi = pot.end() - b * f.t.back();
    const double from = std::min(lo, hi), to = std::max(lo, hi);
    for (double a = from; a <= to + 1e-12; a += 0.01) {
      const double m = affine_misfit(f, pot, a, b, min_inside);
      if (m < best_misfit) best_misfit = m, best = {a, b};
    }
  }
  if (!std::isfinite(best_misfit)) {
    throw InputError("the frames fall outside the recording: no placement of their " +
                     std::to_string(f.t.size()) + " fixes has 80 % of them inside its time");
  }
  return best;
}

struct GaussNewton {
  Eigen::Vector4d p;  // alpha, beta, a, b
  Eigen::VectorXd residual;
  Eigen::MatrixXd jacobian;
  std::vector<std::size_t> used;
};

// Residuals and Jacobian at p over the frames in `keep` inside the recording.
void linearise(const Frames& f, const PotCurve& pot, const std::vector<bool>& keep,
               GaussNewton& g) {
  g.used.clear();
  for (std::size_t k = 0; k < f.t.size(); ++k) {
    if (keep[k] && pot.inside(g.p(2) + g.p(3) * f.t[k])) g.used.push_back(k);
  }
  const auto n = static_cast<Eigen::Index>(g.used.size());
  g.residual.resize(n);
  g.jacobian.resize(n, 4);
  for (Eigen::Index r = 0; r < n; ++r) {
    const std::size_t k = g.used[static_cast<std::size_t>(r)];
    double x = 0, dx = 0;
    pot.at(g.p(2) + g.p(3) * f.t[k], x, dx);
    g.residual(r) = f.theta[k] - g.p(0) - g.p(1) * x;
    g.jacobian.row(r) << 1.0, x, g.p(1) * dx, g.p(1) * dx * f.t[k];
  }
}

void solve(const Frames& f, const PotCurve& pot, const std::vector<bool>& keep, GaussNewton& g) {
  for (int it = 0; it < 50; ++it) {
    linearise(f, pot, keep, g);
    if (g.used.size() < 20)
      throw InputError("fewer than 20 frames with a fix inside the recording");
    const Eigen::Vector4d step = g.jacobian.colPivHouseholderQr().solve(g.residual);
    g.p += step;
    if (std::abs(step(3)) < 1e-13 && std::abs(step(2)) < 1e-10) break;
  }
  linearise(f, pot, keep, g);
}

Frames fixed_frames(const ClockFitInput& in, Eigen::Index& rejected) {
  Frames f;
  rejected = 0;
  for (Eigen::Index k = 0; k < in.frame_t_s.size(); ++k) {
    if (!std::isfinite(in.theta_deg(k)) || !std::isfinite(in.frame_t_s(k))) {
      ++rejected;
      continue;
    }
    f.t.push_back(in.frame_t_s(k));
    f.theta.push_back(in.theta_deg(k));
  }
  if (f.t.size() < 20) {
    throw InputError("the logger's clock needs at least 20 frames with a fix, not " +
                     std::to_string(f.t.size()));
  }
  for (std::size_t k = 1; k < f.t.size(); ++k) {
    if (!(f.t[k] > f.t[k - 1])) throw InputError("frame times must increase");
  }
  f.t_mid = (f.t.front() + f.t.back()) / 2.0;
  for (double& t : f.t) t -= f.t_mid;
  return f;
}

void check_input(const ClockFitInput& in) {
  if (in.frame_t_s.size() != in.theta_deg.size()) {
    throw InputError("frame times and angles differ in length");
  }
  if (in.t_s.size() != in.pot_V.size() || in.t_s.size() < 4) {
    throw InputError("the logger's times and pot samples differ in length or are fewer than 4");
  }
  if (!in.pot_V.allFinite() || !in.t_s.allFinite() || !(in.t_s(in.t_s.size() - 1) > in.t_s(0))) {
    throw InputError("the logger's times and pot samples must be finite, times increasing");
  }
}

}  // namespace

LoggerClock fit_logger_clock(const ClockFitInput& in) {
  check_input(in);
  LoggerClock out;
  const Frames f = fixed_frames(in, out.frames_rejected);
  const Eigen::Map<const Eigen::VectorXd> theta(f.theta.data(),
                                                static_cast<Eigen::Index>(f.theta.size()));
  const double spread_deg = std::sqrt(variance_of(theta));
  if (!(spread_deg > 1e-3)) throw InputError("the frames' angle does not move: no swing to time");
  const PotCurve pot(in.t_s, in.pot_V);
  const Start s = grid_start(f, pot);
  GaussNewton g;
  g.p << 0.0, 1.0, s.a, s.b;
  std::vector<bool> keep(f.t.size(), true);
  {  // alpha and beta at the start, so the first step moves only the clock
    linearise(f, pot, keep, g);
    const Eigen::Vector2d ab = g.jacobian.leftCols(2).colPivHouseholderQr().solve(
        g.residual + g.jacobian.leftCols(2) * g.p.head(2));
    g.p.head(2) = ab;
  }
  solve(f, pot, keep, g);
  const Eigen::VectorXd abs_r = g.residual.cwiseAbs();
  std::vector<double> sorted(abs_r.data(), abs_r.data() + abs_r.size());
  // The floor keeps a nearly noise-free fit from dropping frames for the pot interpolant's
  // micro-degrees: a wrong fix worth removing is far above a thousandth of the swing.
  const double limit = std::max(6.0 * 1.4826 * quantile_of(sorted, 0.5), 1e-3 * spread_deg);
  Eigen::Index outliers = 0;
  for (Eigen::Index r = 0; r < abs_r.size(); ++r) {
    if (abs_r(r) > limit) keep[g.used[static_cast<std::size_t>(r)]] = false, ++outliers;
  }
  if (outliers > 0) solve(f, pot, keep, g);
  const auto n = static_cast<double>(g.used.size());
  const double rms = std::sqrt(g.residual.squaredNorm() / n);
  if (rms > 0.1 * spread_deg) {
    throw InputError("the frames do not follow the recording's pot (residual " +
                     std::to_string(rms) + " deg against a spread of " +
                     std::to_string(spread_deg) + " deg): are they of another trial?");
  }
  out.tau_frames =
      integrated_autocorrelation_time(g.residual, std::max<Eigen::Index>(1, g.residual.size() / 4));
  const Eigen::Matrix4d jtj = g.jacobian.transpose() * g.jacobian;
  const double sigma2 = g.residual.squaredNorm() / (n - 4.0);
  const Eigen::Matrix4d cov = jtj.inverse() * sigma2 * out.tau_frames;
  out.rate = g.p(3);
  out.rate_std = std::sqrt(cov(3, 3));
  out.offset_s = g.p(2) - g.p(3) * f.t_mid;
  out.frames_used = static_cast<Eigen::Index>(g.used.size());
  out.frames_rejected += static_cast<Eigen::Index>(f.t.size()) - out.frames_used;
  out.residual_rms_deg = rms;
  return out;
}

CalibrationInput on_outside_clock(const CalibrationInput& input, const LoggerClock& clock) {
  if (!(clock.rate > 0) || !std::isfinite(clock.offset_s)) {
    throw InputError("the logger's clock rate must be positive and its offset finite");
  }
  const auto map = [&](double t) { return (t - clock.offset_s) / clock.rate; };
  CalibrationInput out = input;
  out.t_s = input.t_s.unaryExpr(map);
  for (TimeWindow& w : out.rest_periods) w.start_s = map(w.start_s), w.end_s = map(w.end_s);
  if (out.release_t_s) out.release_t_s = map(*out.release_t_s);
  out.clock_fit_rel_std = clock.rate_std / clock.rate;
  out.clock_fit_dof = static_cast<double>(clock.frames_used) / clock.tau_frames - 4.0;
  return out;
}

}  // namespace gyrorig::calib
