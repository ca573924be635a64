#include "swing_detection.hpp"

#include <algorithm>
#include <cmath>

#include "gyrorig/core/error.hpp"
#include "message_format.hpp"

namespace gyrorig::calib {

using Eigen::Index;
using Eigen::VectorXd;

// The first and last kernel_half samples are left out of every estimate: there the filtered
// output leans on the odd reflection about a single noisy end sample (for the rate, a
// one-sided difference), which offsets the whole padding.
Swing detect_swing(const VectorXd& omega_dps, const std::vector<char>& at_rest, Index kernel_half,
                   double fs, double min_rate_dps) {
  const Index valid_begin = kernel_half, valid_end = omega_dps.size() - kernel_half;
  Swing sw;
  sw.begin = -1;
  for (Index i = valid_begin; i < valid_end; ++i) {
    if (at_rest[static_cast<std::size_t>(i)]) continue;
    sw.peak_rate_dps = std::max(sw.peak_rate_dps, std::abs(omega_dps(i)));
    if (std::abs(omega_dps(i)) > min_rate_dps) {
      if (sw.begin < 0) sw.begin = i;
      sw.end = i + 1;
    }
  }
  if (sw.begin < 0 || sw.end - sw.begin < static_cast<Index>(std::lround(2.0 * fs))) {
    throw core::InputError("swing too small: the pendulum's speed peaks at " +
                           num(sw.peak_rate_dps, "%.1f") + " deg/s and stays above the " +
                           num(min_rate_dps, "%.1f") +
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
  return sw;
}

namespace {

double release_angle_deg(const PendulumSignals& s, const RestSamples& rest,
                         const PendulumFit& fit) {
  double sum = 0.0;
  Index cnt = 0;
  for (const auto& w : rest.windows) {
    for (Index i : w) {
      if (s.t_s(i) < fit.release_t_s) {
        sum += s.angle_deg(i);
        ++cnt;
      }
    }
  }
  // One half swing before the first turning point: opposite side, exp(delta / 2) larger.
  const double eq = fit.pendulum.equilibrium_deg;
  return cnt > 0 ? sum / static_cast<double>(cnt)
                 : eq - (fit.turning_points.front().angle_deg - eq) *
                            std::exp(0.5 * fit.pendulum.log_decrement);
}

void model_rms_errors(const PendulumSignals& s, Index motion_end, PendulumFit& fit) {
  double ss = 0.0, ss10 = 0.0;
  Index cnt = 0, cnt10 = 0;
  for (Index i = 0; i < motion_end; ++i) {
    if (s.t_s(i) < fit.release_t_s) continue;
    const double d = fit.model_angle_deg(i) - s.angle_deg(i);
    ss += d * d;
    ++cnt;
    if (s.t_s(i) < fit.release_t_s + 10.0) {
      ss10 += d * d;
      ++cnt10;
    }
  }
  fit.pendulum.model_rms_error_deg = cnt ? std::sqrt(ss / static_cast<double>(cnt)) : 0.0;
  fit.pendulum.model_rms_error_first_10s_deg =
      cnt10 ? std::sqrt(ss10 / static_cast<double>(cnt10)) : 0.0;
}

}  // namespace

PendulumFit fit_pendulum(const PendulumSignals& s, const Swing& sw, const RestSamples& rest,
                         std::optional<double> release_t_s) {
  PendulumFit fit;
  fit.turning_points = find_turning_points(s.t_s, s.angle_filtered_deg, s.omega_dps, sw.begin,
                                           sw.motion_end, /*min_swing_deg=*/1.0);
  fit.pendulum = identify_pendulum(fit.turning_points);
  if (release_t_s) {
    fit.release_t_s = *release_t_s;
  } else {
    fit.release_t_s = fit.turning_points.front().t_s - 0.5 * fit.pendulum.damped_period_s;
    fit.release_estimated = true;
  }
  fit.release_angle_deg = release_angle_deg(s, rest, fit);
  fit.model_angle_deg = second_order_response(s.t_s, fit.release_t_s, fit.release_angle_deg,
                                              fit.pendulum.equilibrium_deg, fit.pendulum.zeta,
                                              fit.pendulum.omega_n_rad_s);
  model_rms_errors(s, sw.motion_end, fit);
  return fit;
}

}  // namespace gyrorig::calib
