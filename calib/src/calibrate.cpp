#include "gyrorig/calib/calibrate.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/calib/calib_error.hpp"
#include "gyrorig/calib/delay.hpp"
#include "gyrorig/calib/derivative.hpp"
#include "gyrorig/calib/integrated.hpp"
#include "gyrorig/calib/line_fit.hpp"
#include "gyrorig/calib/stats.hpp"

namespace gyrorig::calib {
namespace {

using Eigen::Index;
using Eigen::VectorXd;

std::string num(double v, const char* f = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string window_text(const TimeWindow& w) {
  return num(w.start_s, "%.3f") + "-" + num(w.end_s, "%.3f") + " s";
}

void require_finite(const VectorXd& x, const std::string& what) {
  for (Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) {
      throw CalibError(what + " sample " + std::to_string(i) + " is not a number");
    }
  }
}

// Variance about each window's own mean, pooled over the windows, of x at the samples given.
double pooled_variance(const VectorXd& x, const std::vector<std::vector<Index>>& windows) {
  double ss = 0.0;
  Index dof = 0;
  for (const auto& w : windows) {
    if (w.size() < 2) continue;
    double m = 0.0;
    for (Index i : w) m += x(i);
    m /= static_cast<double>(w.size());
    for (Index i : w) ss += (x(i) - m) * (x(i) - m);
    dof += static_cast<Index>(w.size()) - 1;
  }
  return dof > 0 ? ss / static_cast<double>(dof) : 0.0;
}

// The rest windows without the samples within `margin` of their ends, where the filtered
// signal already feels the swing through the filter's kernel.
std::vector<std::vector<Index>> shrink(const std::vector<std::vector<Index>>& windows,
                                       Index margin) {
  std::vector<std::vector<Index>> out;
  for (const auto& w : windows) {
    if (static_cast<Index>(w.size()) > 2 * margin + 1) {
      out.emplace_back(w.begin() + margin, w.end() - margin);
    }
  }
  return out;
}

// White-noise variance gain of: differentiate (optional), then the forward-backward ZPLP.
double white_noise_gain(const ZplpDesign& z, bool differentiated) {
  VectorXd g = zero_phase_kernel(z);
  if (!differentiated) return g.squaredNorm();
  // Central difference [1, 0, -1] * fs / 2 convolved with the kernel.
  VectorXd d = VectorXd::Zero(g.size() + 2);
  d.head(g.size()) += g;
  d.tail(g.size()) -= g;
  d *= 0.5 * z.sample_rate_Hz;
  return d.squaredNorm();
}

// d(effective slope)/d(coefficients) for the mean local slope p'(theta) over samples with
// weights w: g_k = k E_w[theta^(k-1)].
Eigen::VectorXd local_slope_gradient(const PotFit& pot, const std::vector<double>& theta,
                                     const std::vector<double>& w) {
  const Eigen::Index m = pot.coefficients.size();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m);
  double sw = 0.0;
  for (std::size_t i = 0; i < theta.size(); ++i) {
    double p = 1.0;  // theta^(k-1)
    for (Eigen::Index k = 1; k < m; ++k) {
      g(k) += w[i] * static_cast<double>(k) * p;
      p *= theta[i];
    }
    sw += w[i];
  }
  return sw > 0.0 ? Eigen::VectorXd(g / sw) : g;
}

// FNV-1a: a fixed, platform-independent hash of a channel name.
std::uint64_t name_hash(const std::string& name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

struct Swing {
  Index begin = 0, end = 0;  // |omega| above threshold from begin to end - 1
  Index motion_end = 0;      // where the next rest window starts (or n)
};

}  // namespace

double uniform_sample_rate_Hz(const Eigen::Ref<const VectorXd>& t) {
  const Index n = t.size();
  if (n < 3) throw CalibError("the recording holds fewer than 3 samples");
  std::vector<double> dt(static_cast<std::size_t>(n - 1));
  for (Index i = 1; i < n; ++i) {
    const double d = t(i) - t(i - 1);
    if (!(d > 0.0)) {
      throw CalibError("time does not increase at sample " + std::to_string(i) + " (" +
                       num(t(i - 1), "%.6f") + " s then " + num(t(i), "%.6f") +
                       " s); the logger's time stamps must increase");
    }
    dt[static_cast<std::size_t>(i - 1)] = d;
  }
  const double med = quantile_of(dt, 0.5);
  for (Index i = 1; i < n; ++i) {
    const double d = dt[static_cast<std::size_t>(i - 1)];
    if (std::abs(d - med) > 0.05 * med) {
      throw CalibError("time step before sample " + std::to_string(i) +
                       " (t = " + num(t(i), "%.6f") + " s) is " + num(d, "%.6g") +
                       " s against a median of " + num(med, "%.6g") +
                       " s: a gap or jitter; the filters need a uniform sample clock");
    }
  }
  return static_cast<double>(n - 1) / (t(n - 1) - t(0));
}

CalibrationResult calibrate(const CalibrationInput& in, const CalibrationOptions& opt) {
  const Index n = in.t_s.size();
  CalibrationResult res;
  if (in.pot_V.size() != n) throw CalibError("the pot signal and the time differ in length");
  if (in.gyros.empty()) throw CalibError("no gyro channel to calibrate");
  for (const auto& g : in.gyros) {
    if (g.V.size() != n) throw CalibError("gyro '" + g.name + "' and the time differ in length");
  }
  if (!(opt.min_rate_dps > 0.0)) throw CalibError("the rate threshold must be positive");
  if (opt.bootstrap_replicates < 20) {
    throw CalibError("at least 20 bootstrap replicates are needed for an uncertainty");
  }
  require_finite(in.t_s, "time");
  require_finite(in.pot_V, "pot");
  for (const auto& g : in.gyros) require_finite(g.V, "gyro '" + g.name + "'");
  const double fs = uniform_sample_rate_Hz(in.t_s);
  res.sample_rate_Hz = fs;
  res.t_s = in.t_s;

  // Steps 1-2: the pot calibration and the angle.
  if (in.pot_static) {
    res.pot = fit_pot_static(*in.pot_static, opt.pot_order);
  } else if (in.pot_given) {
    res.pot = *in.pot_given;
  } else {
    throw CalibError("no potentiometer calibration: give a static table or slope and offset");
  }
  if (in.pot_V.maxCoeff() - in.pot_V.minCoeff() <= 0.0) {
    throw CalibError(
        "the pot signal is constant over the whole recording: the pendulum never "
        "moved, or the pot column is not the potentiometer");
  }
  res.angle_deg = pot_angles_deg(res.pot, in.pot_V);

  // Steps 3-4: the rate, the ZPLP.
  res.zplp = design_zplp(fs, opt.cutoff_Hz, opt.stop_Hz, opt.attenuation_dB);
  const VectorXd omega_raw = differentiate(res.angle_deg, fs);
  res.omega_dps = zero_phase_filter(res.zplp, omega_raw);
  const VectorXd angle_f = zero_phase_filter(res.zplp, res.angle_deg);
  const Index kernel_half = res.zplp.taps - 1;

  // Rest periods.
  if (in.rest_periods.empty()) {
    throw CalibError(
        "no rest period: say when the pendulum was still (before the release, "
        "after the stop), e.g. --rest 0:4.9");
  }
  res.rest_periods = in.rest_periods;
  std::vector<std::vector<Index>> rest;
  for (const auto& w : in.rest_periods) {
    std::vector<Index> idx = samples_in_windows(in.t_s, {w});
    if (idx.size() < 10) {
      throw CalibError("rest period " + window_text(w) + " holds " + std::to_string(idx.size()) +
                       " samples; at least 10 are needed (the recording spans " +
                       num(in.t_s(0), "%.3f") + "-" + num(in.t_s(n - 1), "%.3f") + " s)");
    }
    rest.push_back(std::move(idx));
  }
  const auto rest_inner = shrink(rest, kernel_half);
  for (std::size_t w = 0; w < rest_inner.size(); ++w) {
    for (Index i : rest_inner[w]) {
      if (std::abs(res.omega_dps(i)) > 0.5 * opt.min_rate_dps) {
        throw CalibError("the pendulum moves during the rest period (its speed reaches " +
                         num(std::abs(res.omega_dps(i)), "%.1f") + " deg/s at t = " +
                         num(in.t_s(i), "%.3f") + " s): give a rest period when it was still");
      }
    }
  }
  std::vector<char> at_rest(static_cast<std::size_t>(n), 0);
  for (const auto& w : rest) {
    for (Index i : w) at_rest[static_cast<std::size_t>(i)] = 1;
  }

  // The swing: where |omega| exceeds the threshold. The first and last taps - 1 samples of
  // every filtered signal are left out of every estimate: there the output leans on the odd
  // reflection about a single noisy end sample (for the rate, a one-sided difference), which
  // offsets the whole padding.
  const Index valid_begin = kernel_half, valid_end = n - kernel_half;
  Swing sw;
  sw.begin = -1;
  for (Index i = valid_begin; i < valid_end; ++i) {
    if (at_rest[static_cast<std::size_t>(i)]) continue;
    res.peak_rate_dps = std::max(res.peak_rate_dps, std::abs(res.omega_dps(i)));
    if (std::abs(res.omega_dps(i)) > opt.min_rate_dps) {
      if (sw.begin < 0) sw.begin = i;
      sw.end = i + 1;
    }
  }
  if (sw.begin < 0 || sw.end - sw.begin < static_cast<Index>(std::lround(2.0 * fs))) {
    throw CalibError("swing too small: the pendulum's speed peaks at " +
                     num(res.peak_rate_dps, "%.1f") + " deg/s and stays above the " +
                     num(opt.min_rate_dps, "%.1f") +
                     " deg/s threshold for less than 2 s; release it from a larger angle or "
                     "lower --min-rate-dps");
  }
  sw.motion_end = valid_end;
  for (Index i = sw.end; i < valid_end; ++i) {
    if (at_rest[static_cast<std::size_t>(i)]) {
      sw.motion_end = i;
      break;
    }
  }
  res.swing_begin = sw.begin;
  res.swing_end = sw.end;

  // Step 8: turning points, Ogata's identification, the paper's model.
  const auto tps = find_turning_points(in.t_s, angle_f, res.omega_dps, sw.begin, sw.motion_end,
                                       /*min_swing_deg=*/1.0);
  res.pendulum = identify_pendulum(tps);
  if (in.release_t_s) {
    res.release_t_s = *in.release_t_s;
  } else {
    // The release is itself a turning point (omega = 0), half a period before the first one.
    res.release_t_s = tps.front().t_s - 0.5 * res.pendulum.damped_period_s;
    res.release_estimated = true;
  }
  {
    // Release angle: the mean angle of the rest samples before the release, else the model's
    // turning point.
    double sum = 0.0;
    Index cnt = 0;
    for (const auto& w : rest) {
      for (Index i : w) {
        if (in.t_s(i) < res.release_t_s) {
          sum += res.angle_deg(i);
          ++cnt;
        }
      }
    }
    // One half swing before the first turning point: opposite side, exp(delta / 2) larger.
    const double eq = res.pendulum.equilibrium_deg;
    res.release_angle_deg =
        cnt > 0 ? sum / static_cast<double>(cnt)
                : eq - (tps.front().angle_deg - eq) * std::exp(0.5 * res.pendulum.log_decrement);
  }
  res.model_angle_deg = second_order_response(in.t_s, res.release_t_s, res.release_angle_deg,
                                              res.pendulum.equilibrium_deg, res.pendulum.zeta,
                                              res.pendulum.omega_n_rad_s);
  {
    double ss = 0.0, ss10 = 0.0;
    Index cnt = 0, cnt10 = 0;
    for (Index i = 0; i < sw.motion_end; ++i) {
      if (in.t_s(i) < res.release_t_s) continue;
      const double d = res.model_angle_deg(i) - res.angle_deg(i);
      ss += d * d;
      ++cnt;
      if (in.t_s(i) < res.release_t_s + 10.0) {
        ss10 += d * d;
        ++cnt10;
      }
    }
    res.pendulum.model_rms_error_deg = cnt ? std::sqrt(ss / static_cast<double>(cnt)) : 0.0;
    res.pendulum.model_rms_error_first_10s_deg =
        cnt10 ? std::sqrt(ss10 / static_cast<double>(cnt10)) : 0.0;
  }

  // Noise of the filtered reference, for the errors-in-variables fit: measured at rest, and
  // never below what the ADC step alone gives.
  const double deg_per_V = std::abs(1.0 / res.pot.slope_V_per_deg);
  const double gain_rate = white_noise_gain(res.zplp, true);
  const double gain_level = white_noise_gain(res.zplp, false);
  double var_ref =
      std::max(pooled_variance(res.angle_deg, rest), std::pow(in.pot_lsb_V * deg_per_V, 2) / 12.0) *
      gain_rate;
  if (!rest_inner.empty()) var_ref = std::max(var_ref, pooled_variance(res.omega_dps, rest_inner));

  const Index n_sw = sw.end - sw.begin;
  const VectorXd omega_sw = res.omega_dps.segment(sw.begin, n_sw);

  for (std::size_t gi = 0; gi < in.gyros.size(); ++gi) {
    const GyroSignal& g = in.gyros[gi];
    GyroCalibration out;
    out.name = g.name;
    out.datasheet = g.datasheet;
    if (g.V.maxCoeff() - g.V.minCoeff() <= 0.0) {
      throw CalibError("gyro '" + g.name + "' is constant over the whole recording (" +
                       num(g.V(0), "%.4f") + " V): is it connected, and is it the right column?");
    }
    // Step 5.
    out.zero_bias = estimate_zero_bias(g.V, rest, in.gyro_lsb_V);
    const double zb = out.zero_bias.value_V;
    out.zero_bias_V = normal_estimate(zb, out.zero_bias.std_error_V, "effective sample size");

    out.V_filtered = zero_phase_filter(res.zplp, g.V);
    VectorXd v_comp = out.V_filtered, v_raw_comp = g.V;
    if (opt.compensate_delay) {
      const auto max_lag =
          std::max<Index>(1, static_cast<Index>(std::lround(opt.max_delay_s * fs)));
      const double d =
          estimate_delay_samples(res.omega_dps, out.V_filtered, sw.begin, sw.end, max_lag);
      out.delay_s = d / fs;
      v_comp = advance_signal(out.V_filtered, d);
      v_raw_comp = advance_signal(g.V, d);
    }

    // Steps 6-7: the paper's pointwise Kc and its frequency distribution.
    out.pointwise = pointwise_scale(v_comp, zb, res.omega_dps, opt.min_rate_dps, sw.begin, sw.end);
    if (out.pointwise.kc_V_per_dps.size() < 50) {
      throw CalibError("swing too small: only " + std::to_string(out.pointwise.index.size()) +
                       " samples above " + num(opt.min_rate_dps, "%.1f") +
                       " deg/s for the pointwise scale factor");
    }
    out.histogram = make_histogram(out.pointwise.kc_V_per_dps);
    const double kc_mode = histogram_mode(out.histogram);

    // Joint least squares and Deming over the swing.
    const VectorXd v_sw = v_comp.segment(sw.begin, n_sw);
    const double x0 = omega_sw.mean(), y0 = v_sw.mean();
    const auto prefix = line_prefix_sums(omega_sw, v_sw, x0, y0);
    const LineSums all = prefix.back();
    const Line ls = ols_line(all, x0, y0);
    out.least_squares_zero_bias_V = ls.intercept;
    out.least_squares_naive_std_error = ols_slope_naive_std_error(all);
    const VectorXd resid =
        v_sw - (ls.slope * omega_sw).array().matrix() - VectorXd::Constant(n_sw, ls.intercept);
    const double tau = integrated_autocorrelation_time(resid, n_sw / 4);
    // At least the correlation length of filtered white noise (the zero-phase kernel is
    // 2 taps - 1 long, so its autocorrelation reaches 2 (2 taps - 2) samples... of which the
    // kernel length holds nearly all): shorter blocks cut through that correlation, and for
    // the blue noise of a differentiated pot they overstate the variance.
    out.block_length = std::min<Index>(std::max(block_length(n_sw, tau), 2 * res.zplp.taps - 1),
                                       std::max<Index>(1, n_sw / 10));
    double var_gyro =
        std::max(pooled_variance(g.V, rest), std::pow(in.gyro_lsb_V, 2) / 12.0) * gain_level;
    if (!rest_inner.empty())
      var_gyro = std::max(var_gyro, pooled_variance(out.V_filtered, rest_inner));
    out.deming_lambda =
        var_ref > 0.0 ? var_gyro / var_ref : std::numeric_limits<double>::infinity();
    const Line tls = deming_line(all, out.deming_lambda, x0, y0);

    // The integrated form over the half swings that reach the threshold.
    // +- 5 % of a period around each turning point: (2 pi 0.05)^6 / 720 = 1.3e-6.
    const auto half_window = std::max<Eigen::Index>(
        4, static_cast<Eigen::Index>(std::lround(0.05 * res.pendulum.damped_period_s * fs)));
    const auto ends = align_to_zero_crossings(
        tps, (v_comp.array() - ls.intercept).matrix(),
        static_cast<Index>(std::lround(0.2 * res.pendulum.damped_period_s * fs)));
    const HalfSwings hs = half_swings(v_raw_comp, zb, res.angle_deg, ends, fs, half_window);
    Index k0 = -1, k1 = -1;
    for (Index k = 0; k + 1 < static_cast<Index>(tps.size()); ++k) {
      const Index a = ends[static_cast<std::size_t>(k)].index,
                  b = ends[static_cast<std::size_t>(k + 1)].index;
      if (res.omega_dps.segment(a, b - a + 1).cwiseAbs().maxCoeff() > opt.min_rate_dps) {
        if (k0 < 0) k0 = k;
        k1 = k + 1;
      }
    }
    if (k0 < 0 || k1 - k0 < 4) {
      throw CalibError("swing too small: fewer than 4 half swings reach " +
                       num(opt.min_rate_dps, "%.1f") + " deg/s for the integrated form");
    }
    out.n_half_swings = k1 - k0;
    const IntegratedFit integ = fit_integrated(hs, k0, k1);
    out.integrated_zero_bias_offset_V = integ.zero_bias_offset_V;

    // The pot slope each method effectively uses, and its uncertainty: LS and TLS weight the
    // local slope by omega^2, the histogram counts every sample above the threshold alike,
    // the integrated form uses secants between turning points weighted by dtheta^2.
    if (res.pot.from_table) {
      std::vector<double> th, w;
      for (Index i = sw.begin; i < sw.end; ++i) {
        th.push_back(res.angle_deg(i));
        w.push_back(res.omega_dps(i) * res.omega_dps(i));
      }
      out.pot_slope_rel_std_swing =
          pot_slope_rel_std(res.pot, local_slope_gradient(res.pot, th, w));
      th.clear();
      w.clear();
      for (Index i : out.pointwise.index) {
        th.push_back(res.angle_deg(i));
        w.push_back(1.0);
      }
      out.pot_slope_rel_std_pointwise =
          pot_slope_rel_std(res.pot, local_slope_gradient(res.pot, th, w));
      const Index m = res.pot.coefficients.size();
      Eigen::VectorXd grad = Eigen::VectorXd::Zero(m);
      double swt = 0.0;
      for (Index k = k0; k < k1; ++k) {
        const double a = res.angle_deg(ends[static_cast<std::size_t>(k)].index);
        const double b = res.angle_deg(ends[static_cast<std::size_t>(k + 1)].index);
        const double wk = (b - a) * (b - a);
        for (Index j = 1; j < m; ++j) {
          grad(j) += wk *
                     (std::pow(b, static_cast<double>(j)) - std::pow(a, static_cast<double>(j))) /
                     (b - a);
        }
        swt += wk;
      }
      out.pot_slope_rel_std_half_swings = pot_slope_rel_std(res.pot, grad / swt);
    } else {
      out.pot_slope_rel_std_swing = out.pot_slope_rel_std_pointwise =
          out.pot_slope_rel_std_half_swings = opt.pot_slope_rel_std;
    }

    // The paper's method takes ZB from the rest period, but what matters to Kc(t) = (V - ZB)
    // / omega is the bias during the swing: any difference e(t) shifts Kc(t) by e / omega,
    // most near the threshold. The bias after the rest period wanders (bias instability,
    // rate random walk, g-sensitivity); the joint fit measures it: in 5 s windows of the
    // swing, b_w = mean(V - Kc_LS omega). Their RMS distance from ZB joins ZB's standard
    // error as a Type B part of the ZB uncertainty the paper's method carries.
    {
      const Index win = std::max<Index>(1, static_cast<Index>(std::lround(5.0 * fs)));
      double ss = 0.0;
      Index nw = 0;
      for (Index a = 0; a + win <= n_sw; a += win) {
        const double b = (v_sw.segment(a, win) - ls.slope * omega_sw.segment(a, win)).mean();
        ss += (b - zb) * (b - zb);
        ++nw;
      }
      out.zero_bias_swing_shift_V = nw > 0 ? std::sqrt(ss / static_cast<double>(nw))
                                           : std::abs(out.least_squares_zero_bias_V - zb);
    }
    const double zb_swing_std = std::hypot(out.zero_bias.std_error_V, out.zero_bias_swing_shift_V);

    // Moving-block bootstrap of every estimator at once. Each replicate also draws the pot
    // slope error (every Kc scales with the slope) and, for the paper's method which takes ZB
    // from the rest period, the ZB error.
    // The stream follows the channel's name, not its place in the list, so a channel's
    // intervals do not depend on which others are calibrated with it.
    Rng rng(derive_seed(opt.seed, name_hash(g.name)));
    const int B = opt.bootstrap_replicates;
    std::vector<double> r_mode, r_ls, r_tls, r_int;
    r_mode.reserve(B);
    r_ls.reserve(B);
    r_tls.reserve(B);
    r_int.reserve(B);
    // Pointwise Kc by sample of the swing (NaN where not used), and its ZB sensitivity.
    VectorXd kc_at = VectorXd::Constant(n_sw, std::numeric_limits<double>::quiet_NaN());
    VectorXd inv_w = VectorXd::Zero(n_sw);
    for (std::size_t j = 0; j < out.pointwise.index.size(); ++j) {
      const Index i = out.pointwise.index[j] - sw.begin;
      kc_at(i) = out.pointwise.kc_V_per_dps(static_cast<Index>(j));
      inv_w(i) = 1.0 / omega_sw(i);
    }
    std::vector<IntegratedSums> iprefix(static_cast<std::size_t>(k1 - k0 + 1));
    for (Index k = k0; k < k1; ++k) {
      iprefix[static_cast<std::size_t>(k - k0 + 1)] = iprefix[static_cast<std::size_t>(k - k0)];
      iprefix[static_cast<std::size_t>(k - k0 + 1)] += integrated_sums(hs, k, k + 1);
    }
    const Index m_hs = k1 - k0;
    Eigen::VectorXd resid_hs(m_hs);
    for (Index k = 0; k < m_hs; ++k) {
      resid_hs(k) = hs.integral_Vs(k0 + k) - integ.kc_V_per_dps * hs.delta_theta_deg(k0 + k) -
                    integ.zero_bias_offset_V * hs.duration_s(k0 + k);
    }
    const Index L_hs = block_length(m_hs, integrated_autocorrelation_time(resid_hs, m_hs / 4));
    // For the histogram, the pot's error enters sample by sample: a coefficient error dc makes
    // the local slope, and so Kc(t), wrong by the factor 1 + dp'(theta) / p'(theta), which
    // differs along the swing for a curved fit. Each replicate draws dc ~ N(0, C) (C the
    // static fit's covariance) and rescales every Kc(t); a single effective slope would miss
    // how the mode samples that error.
    const Index m_c = res.pot.coefficients.size();
    const bool pot_per_sample =
        res.pot.from_table && res.pot.coefficient_covariance.rows() == m_c && m_c > 1;
    std::vector<double> slope_basis;  // n_sw x m_c, row major: d(ratio)/dc_k
    Eigen::MatrixXd cov_root;         // cov_root * cov_root' = C
    if (pot_per_sample) {
      slope_basis.assign(static_cast<std::size_t>(n_sw * m_c), 0.0);
      for (Index i0 : out.pointwise.index) {
        const double th = res.angle_deg(i0);
        double dp = 0.0, p = 1.0;
        for (Index k = 1; k < m_c; ++k, p *= th)
          dp += static_cast<double>(k) * res.pot.coefficients(k) * p;
        p = 1.0;
        for (Index k = 1; k < m_c; ++k, p *= th) {
          slope_basis[static_cast<std::size_t>((i0 - sw.begin) * m_c + k)] =
              static_cast<double>(k) * p / dp;
        }
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(res.pot.coefficient_covariance);
      cov_root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
    }
    Eigen::VectorXd dc = Eigen::VectorXd::Zero(m_c), zc(m_c);
    std::vector<Index> starts, hs_starts;
    Histogram hb = out.histogram;
    const double lo = hb.edges(0), inv_bw = 1.0 / hb.bin_width;
    const auto bins = static_cast<Index>(hb.counts.size());
    for (int b = 0; b < B; ++b) {
      const double z = rng.normal();
      const double f_pw = pot_per_sample ? 1.0 : 1.0 + out.pot_slope_rel_std_pointwise * z;
      if (pot_per_sample) {
        for (Index k = 0; k < m_c; ++k) zc(k) = rng.normal();
        dc = cov_root * zc;
      }
      const double f_sw = 1.0 + out.pot_slope_rel_std_swing * z;
      const double f_hs = 1.0 + out.pot_slope_rel_std_half_swings * z;
      const double dzb = zb_swing_std * rng.normal();
      draw_block_starts(rng, n_sw, out.block_length, starts);
      LineSums s;
      std::fill(hb.counts.begin(), hb.counts.end(), 0L);
      for (Index st : starts) {
        s += prefix[static_cast<std::size_t>(st + out.block_length)] -
             prefix[static_cast<std::size_t>(st)];
        for (Index i = st; i < st + out.block_length; ++i) {
          if (inv_w(i) == 0.0) continue;
          double ratio = 1.0;
          if (pot_per_sample) {
            const double* row = slope_basis.data() + i * m_c;
            for (Index k = 1; k < m_c; ++k) ratio += row[k] * dc(k);
          }
          const double pos = ((kc_at(i) - dzb * inv_w(i)) * ratio - lo) * inv_bw;
          if (pos >= 0.0 && pos < static_cast<double>(bins))
            ++hb.counts[static_cast<std::size_t>(pos)];
        }
      }
      hb.modal_bin = std::max_element(hb.counts.begin(), hb.counts.end()) - hb.counts.begin();
      r_mode.push_back(histogram_mode(hb) * f_pw);
      r_ls.push_back(ols_line(s, x0, y0).slope * f_sw);
      r_tls.push_back(deming_line(s, out.deming_lambda, x0, y0).slope * f_sw);
      draw_block_starts(rng, m_hs, L_hs, hs_starts);
      IntegratedSums is;
      for (Index st : hs_starts) {
        is += iprefix[static_cast<std::size_t>(st + L_hs)] - iprefix[static_cast<std::size_t>(st)];
      }
      r_int.push_back(solve_integrated(is).kc_V_per_dps * f_hs);
    }
    // Degrees of freedom of a bootstrap variance: about one per independent block.
    const std::string how = "moving-block bootstrap";
    const auto dof_sw = static_cast<double>(std::max<Index>(1, n_sw / out.block_length - 1));
    const auto dof_hs = static_cast<double>(std::max<Index>(1, m_hs / L_hs - 1));
    out.histogram_mode =
        scale_estimate(ScaleMethod::histogram_mode,
                       t_estimate(kc_mode, summarize_replicates(r_mode).std_error, dof_sw, how));
    out.least_squares =
        scale_estimate(ScaleMethod::least_squares,
                       t_estimate(ls.slope, summarize_replicates(r_ls).std_error, dof_sw, how));
    out.total_least_squares =
        scale_estimate(ScaleMethod::total_least_squares,
                       t_estimate(tls.slope, summarize_replicates(r_tls).std_error, dof_sw, how));
    out.integrated = scale_estimate(
        ScaleMethod::integrated,
        t_estimate(integ.kc_V_per_dps, summarize_replicates(r_int).std_error, dof_hs, how));
    out.integrated_block_length = L_hs;

    out.residuals = analyze_residuals(
        resid, (angle_f.segment(sw.begin, n_sw).array() - res.pendulum.equilibrium_deg).matrix(),
        omega_sw);
    out.verdict = judge(out.least_squares, out.zero_bias_V, out.datasheet);
    res.gyros.push_back(std::move(out));
  }
  return res;
}

}  // namespace gyrorig::calib
