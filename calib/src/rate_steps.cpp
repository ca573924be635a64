// The rate table's IEEE estimates: step means and their least-squares line, and the
// position method over whole turns (docs/campaigns.md).
#include "gyrorig/calib/rate_steps.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/fields.hpp"
#include "step_scatter.hpp"

namespace gyrorig::calib {

namespace {

struct Span {
  Eigen::Index begin = 0, end = 0;  // samples with t0 <= t <= t1
};

Span span_of(const Eigen::Ref<const Eigen::VectorXd>& t_s, double t0, double t1) {
  const double* b = t_s.data();
  const double* e = b + t_s.size();
  return {std::lower_bound(b, e, t0) - b, std::upper_bound(b, e, t1) - b};
}

std::string window_name(const char* what, std::size_t i, double t0, double t1) {
  return std::string(what) + " " + std::to_string(i) + " [" + core::format_number(t0) + ", " +
         core::format_number(t1) + "] s";
}

// The window's samples, checked: at least min_samples, every one finite.
Span checked_span(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                  const Eigen::Ref<const Eigen::VectorXd>& V, double t0, double t1,
                  Eigen::Index min_samples, const std::string& name) {
  if (!(t1 > t0) || !std::isfinite(t0) || !std::isfinite(t1)) {
    throw core::InputError(name + ": the window must have finite ends, the end after the start");
  }
  const Span s = span_of(t_s, t0, t1);
  if (s.end - s.begin < min_samples) {
    throw core::InputError(name + ": " + std::to_string(s.end - s.begin) +
                           " samples in the recording, at least " + std::to_string(min_samples) +
                           " needed");
  }
  for (Eigen::Index i = s.begin; i < s.end; ++i) {
    if (!std::isfinite(V(i))) {
      throw core::InputError(name + ": a non-finite output at t = " + core::format_number(t_s(i)) +
                             " s");
    }
  }
  return s;
}

// The random scatter the line's standard errors take, as the variance of one step mean and
// its degrees of freedom. The line's own residuals would count a gyro's deterministic bend
// (its cubic nonlinearity) as random, and the slow bias drift too, which the line's slope
// barely sees when the rates come in +- pairs; either makes the interval cover the line far
// more often than 95 %. With +- pairs: the half-differences d = (y+ - y-) / 2 of each pair,
// whose slope through the origin is the line's and in which the bias, its slow drift and
// the even (g-sensitivity) terms cancel, about the odd cubic k x + c x^3 (pairs - 2 dof);
// Var(d) = Var(y) / 2. Otherwise the means about a full cubic (steps - 4 dof), and below
// that the line's residuals.
std::pair<double, double> random_scatter(const std::vector<RateStepMean>& steps, double x_scale) {
  const std::vector<std::size_t> partner = opposite_pairs(steps);
  if (!partner.empty() && steps.size() >= 6) {
    const auto m = static_cast<Eigen::Index>(steps.size() / 2);
    Eigen::MatrixXd X(m, 2);
    Eigen::VectorXd d(m);
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (!(steps[i].rate_dps > 0.0)) continue;
      const double x = steps[i].rate_dps / x_scale;
      X.row(row) << x, x * x * x;
      d(row++) = 0.5 * (steps[i].mean_V - steps[partner[i]].mean_V);
    }
    const auto [var_d, dof] = scatter_about(X, d);
    return {2.0 * var_d, dof};
  }
  const auto n = static_cast<Eigen::Index>(steps.size());
  Eigen::MatrixXd X(n, 4);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = steps[static_cast<std::size_t>(i)].rate_dps / x_scale;
    X.row(i) << 1.0, x, x * x, x * x * x;
    y(i) = steps[static_cast<std::size_t>(i)].mean_V;
  }
  return scatter_about(X, y);
}

void check_signals(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                   const Eigen::Ref<const Eigen::VectorXd>& V) {
  if (t_s.size() != V.size()) {
    throw core::InputError("rate table: the time and the output have different lengths");
  }
}

}  // namespace

RateStepFit fit_rate_steps(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                           const Eigen::Ref<const Eigen::VectorXd>& V,
                           const std::vector<RateStepWindow>& windows) {
  check_signals(t_s, V);
  if (windows.size() < 3) {
    throw core::InputError("rate table: " + std::to_string(windows.size()) +
                           " rate steps, at least 3 needed for a line with an uncertainty");
  }
  RateStepFit fit;
  double sx = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const RateStepWindow& w = windows[i];
    const Span s =
        checked_span(t_s, V, w.t0_s, w.t1_s, 2, window_name("rate step", i, w.t0_s, w.t1_s));
    const auto seg = V.segment(s.begin, s.end - s.begin);
    RateStepMean m;
    m.rate_dps = w.rate_dps;
    m.samples = seg.size();
    m.mean_V = seg.mean();
    const double var = (seg.array() - m.mean_V).square().sum() / double(m.samples - 1);
    m.std_error_V = std::sqrt(var / double(m.samples));
    fit.steps.push_back(m);
    sx += m.rate_dps;
    sy += m.mean_V;
  }
  const double n = double(fit.steps.size()), xm = sx / n, ym = sy / n;
  double sxx = 0.0, sxy = 0.0, max_abs_rate = 0.0;
  for (const auto& m : fit.steps) {
    sxx += (m.rate_dps - xm) * (m.rate_dps - xm);
    sxy += (m.rate_dps - xm) * (m.mean_V - ym);
    max_abs_rate = std::max(max_abs_rate, std::abs(m.rate_dps));
  }
  if (!(sxx > 0.0)) throw core::InputError("rate table: the steps need two distinct rates");
  const double k = sxy / sxx, b = ym - k * xm;
  double ss = 0.0;
  for (auto& m : fit.steps) {
    m.residual_V = m.mean_V - (k * m.rate_dps + b);
    ss += m.residual_V * m.residual_V;
  }
  auto [s2, dof] = random_scatter(fit.steps, max_abs_rate);
  const char* how = "step means' random scatter (docs/campaigns.md), through the line";
  if (!(dof > 0.0)) {
    dof = n - 2.0;
    s2 = ss / dof;
    how = "least-squares residual scatter over the rate steps";
  }
  fit.line_residual_std_V = std::sqrt(ss / (n - 2.0));
  fit.random_std_V = std::sqrt(s2);
  fit.scale_V_per_dps = t_estimate(k, std::sqrt(s2 / sxx), dof, how);
  fit.bias_V = t_estimate(b, std::sqrt(s2 * (1.0 / n + xm * xm / sxx)), dof, how);
  fit.full_scale_output_V = std::abs(k) * max_abs_rate;
  for (auto& m : fit.steps) {
    m.residual_ppm_fs =
        fit.full_scale_output_V > 0.0 ? m.residual_V / fit.full_scale_output_V * 1e6 : 0.0;
    fit.max_residual_ppm_fs = std::max(fit.max_residual_ppm_fs, std::abs(m.residual_ppm_fs));
  }
  return fit;
}

namespace {

// The rests' pooled scatter about their own means: the output's white noise per sample.
struct RestScatter {
  double noise_V = 0.0, dof = 0.0;
};

RestScatter rest_scatter(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                         const Eigen::Ref<const Eigen::VectorXd>& V,
                         const std::vector<RateStepWindow>& rests) {
  double ss = 0.0, dof = 0.0;
  for (std::size_t i = 0; i < rests.size(); ++i) {
    const auto& r = rests[i];
    const Span s = checked_span(t_s, V, r.t0_s, r.t1_s, 2, window_name("rest", i, r.t0_s, r.t1_s));
    const auto seg = V.segment(s.begin, s.end - s.begin);
    ss += (seg.array() - seg.mean()).square().sum();
    dof += double(seg.size() - 1);
  }
  if (dof < 1.0) throw core::InputError("rate table: position mode needs a rest window");
  return {std::sqrt(ss / dof), dof};
}

// Each move's integral (trapezoid) and duration, and the sample step.
struct Moves {
  std::vector<double> integral_Vs, duration_s;
  double dt_s = 0.0;
};

Moves integrate_moves(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                      const Eigen::Ref<const Eigen::VectorXd>& V,
                      const std::vector<TurnWindow>& moves) {
  Moves out;
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const auto& m = moves[i];
    const Span s = checked_span(t_s, V, m.t0_s, m.t1_s, 2, window_name("turns", i, m.t0_s, m.t1_s));
    double integral = 0.0;
    for (Eigen::Index j = s.begin + 1; j < s.end; ++j) {
      integral += 0.5 * (t_s(j) - t_s(j - 1)) * (V(j) + V(j - 1));
    }
    const double T = t_s(s.end - 1) - t_s(s.begin);
    out.dt_s = T / double(s.end - s.begin - 1);
    out.integral_Vs.push_back(integral);
    out.duration_s.push_back(T);
  }
  return out;
}

}  // namespace

TurnsFit fit_turns(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                   const Eigen::Ref<const Eigen::VectorXd>& V, const std::vector<TurnWindow>& moves,
                   const std::vector<RateStepWindow>& rests) {
  check_signals(t_s, V);
  if (moves.size() < 2) {
    throw core::InputError("rate table: position mode needs two moves (out and back), got " +
                           std::to_string(moves.size()));
  }
  TurnsFit fit;
  const RestScatter rest = rest_scatter(t_s, V, rests);
  fit.noise_V = rest.noise_V;
  const Moves mv = integrate_moves(t_s, V, moves);
  fit.integral_Vs = mv.integral_Vs;
  // Normal equations of I_m = K A_m + b T_m, weighted by 1 / T_m: each integral's white-noise
  // variance is sigma^2 T_m dt, proportional to its length.
  double aa = 0.0, at = 0.0, tt = 0.0, ai = 0.0, ti = 0.0;
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const double A = moves[i].angle_deg, T = mv.duration_s[i], I = mv.integral_Vs[i];
    aa += A * A / T;
    at += A;  // A T / T
    tt += T;
    ai += A * I / T;
    ti += I;
  }
  const double det = aa * tt - at * at;
  if (!(std::abs(det) > 1e-12 * aa * tt)) {
    throw core::InputError(
        "rate table: the moves' angles and durations cannot separate the "
        "scale factor from the bias (give moves of both signs)");
  }
  const double k = (ai * tt - ti * at) / det, b = (aa * ti - at * ai) / det;
  // The variance of I_m per second of move: the rests' white noise, or, with more moves than
  // the two unknowns, the moves' own weighted residuals where those are larger. The bias
  // wanders between the moves (a gyro's flicker: out and back compare it some 10 s apart),
  // which the rests' scatter about their own means cannot show and a third move's residual
  // does; the larger rules, with its own degrees of freedom, as a campaign combines its fits
  // and their spread.
  const double white_unit = fit.noise_V * fit.noise_V * mv.dt_s;
  fit.residual_dof = static_cast<int>(moves.size()) - 2;
  if (fit.residual_dof > 0) {
    double ss = 0.0;
    for (std::size_t i = 0; i < moves.size(); ++i) {
      const double r = mv.integral_Vs[i] - k * moves[i].angle_deg - b * mv.duration_s[i];
      ss += r * r / mv.duration_s[i];
    }
    fit.residual_unit_V2s = ss / fit.residual_dof;
  }
  if (!(fit.residual_unit_V2s > white_unit)) {
    // The rests' thousands of degrees of freedom: the normal's factor.
    const char* how = "white noise at the rests through the integrals";
    fit.scale_V_per_dps = normal_estimate(k, std::sqrt(white_unit * tt / det), how);
    fit.bias_V = normal_estimate(b, std::sqrt(white_unit * aa / det), how);
    fit.scale_V_per_dps.dof = fit.bias_V.dof = rest.dof;
  } else {
    const char* how = "the moves' own residuals (above the rests' white noise: the bias wanders)";
    const double u = fit.residual_unit_V2s, dof = fit.residual_dof;
    fit.scale_V_per_dps = t_estimate(k, std::sqrt(u * tt / det), dof, how);
    fit.bias_V = t_estimate(b, std::sqrt(u * aa / det), dof, how);
  }
  return fit;
}

}  // namespace gyrorig::calib
