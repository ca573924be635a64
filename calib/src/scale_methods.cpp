#include "scale_methods.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/calib/stats.hpp"
#include "gyrorig/core/error.hpp"
#include "message_format.hpp"

namespace gyrorig::calib {

using Eigen::Index;
using Eigen::VectorXd;

PaperScale paper_scale(const VectorXd& v_comp, double zb, const VectorXd& omega_dps,
                       double min_rate_dps, const Swing& sw) {
  PaperScale out;
  out.pointwise = pointwise_scale(v_comp, zb, omega_dps, min_rate_dps, sw.begin, sw.end);
  if (out.pointwise.kc_V_per_dps.size() < 50) {
    throw core::InputError("swing too small: only " + std::to_string(out.pointwise.index.size()) +
                           " samples above " + num(min_rate_dps, "%.1f") +
                           " deg/s for the pointwise scale factor");
  }
  out.histogram = make_histogram(out.pointwise.kc_V_per_dps);
  out.kc_V_per_dps = histogram_mode(out.histogram);
  return out;
}

SwingLineFits fit_swing_lines(const VectorXd& omega_sw, const VectorXd& v_comp, const Swing& sw,
                              Index taps, double var_ref, double var_gyro) {
  const Index n_sw = sw.end - sw.begin;
  SwingLineFits out;
  out.V = v_comp.segment(sw.begin, n_sw);
  out.x0 = omega_sw.mean();
  out.y0 = out.V.mean();
  out.prefix = line_prefix_sums(omega_sw, out.V, out.x0, out.y0);
  const LineSums all = out.prefix.back();
  out.least_squares = ols_line(all, out.x0, out.y0);
  const Line& ls = out.least_squares;
  out.naive_std_error = ols_slope_naive_std_error(all);
  out.residual =
      out.V - (ls.slope * omega_sw).array().matrix() - VectorXd::Constant(n_sw, ls.intercept);
  const double tau = integrated_autocorrelation_time(out.residual, n_sw / 4);
  // At least the correlation length of filtered white noise (the zero-phase kernel is
  // 2 taps - 1 long, so its autocorrelation reaches 2 (2 taps - 2) samples... of which the
  // kernel length holds nearly all): shorter blocks cut through that correlation, and for
  // the blue noise of a differentiated pot they overstate the variance.
  out.block_length = std::min<Index>(std::max(block_length(n_sw, tau), 2 * taps - 1),
                                     std::max<Index>(1, n_sw / 10));
  out.deming_lambda = var_ref > 0.0 ? var_gyro / var_ref : std::numeric_limits<double>::infinity();
  out.deming = deming_line(all, out.deming_lambda, out.x0, out.y0);
  return out;
}

namespace {

// The half swings [begin, end) between the first and the last that reach the threshold.
void reaching_half_swings(const HalfSwingSignals& s, std::size_t turning_points,
                          double min_rate_dps, HalfSwingFit& out) {
  Index k0 = -1, k1 = -1;
  for (Index k = 0; k + 1 < static_cast<Index>(turning_points); ++k) {
    const Index a = out.ends[static_cast<std::size_t>(k)].index,
                b = out.ends[static_cast<std::size_t>(k + 1)].index;
    if (a >= s.first_sample &&
        s.omega_dps.segment(a, b - a + 1).cwiseAbs().maxCoeff() > min_rate_dps) {
      if (k0 < 0) k0 = k;
      k1 = k + 1;
    }
  }
  if (k0 < 0 || k1 - k0 < 4) {
    throw core::InputError("swing too small: fewer than 4 half swings reach " +
                           num(min_rate_dps, "%.1f") + " deg/s for the integrated form");
  }
  out.begin = k0;
  out.end = k1;
}

}  // namespace

HalfSwingFit fit_half_swings(const HalfSwingSignals& s, const PendulumFit& pend, double zb,
                             double zero_intercept_V, double fs, double min_rate_dps) {
  const auto& tps = pend.turning_points;
  const double period = pend.pendulum.damped_period_s;
  // +- 5 % of a period around each turning point: (2 pi 0.05)^6 / 720 = 1.3e-6.
  const auto half_window = std::max<Index>(4, static_cast<Index>(std::lround(0.05 * period * fs)));
  HalfSwingFit out;
  out.angle_half_window = half_window;
  out.ends = align_to_zero_crossings(tps, (s.V_filtered.array() - zero_intercept_V).matrix(),
                                     static_cast<Index>(std::lround(0.2 * period * fs)));
  out.half_swings = half_swings(s.V_raw, zb, s.angle_deg, out.ends, fs, half_window);
  reaching_half_swings(s, tps.size(), min_rate_dps, out);
  out.fit = fit_integrated(out.half_swings, out.begin, out.end);
  return out;
}

HalfSwings half_swing_cubes(const HalfSwingFit& half, const VectorXd& omega_dps,
                            const VectorXd& angle_deg, double fs) {
  const VectorXd omega3 = omega_dps.array().cube().matrix();
  return half_swings(omega3, 0.0, angle_deg, half.ends, fs, half.angle_half_window);
}

}  // namespace gyrorig::calib
