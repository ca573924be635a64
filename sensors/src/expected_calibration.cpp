#include "gyrorig/sensors/expected_calibration.hpp"

#include <algorithm>
#include <cmath>

namespace gyrorig::sensors {

namespace {

// The rate-squared-weighted mean of the board's temperature over the samples from `begin`;
// unweighted where the rate is zero throughout, and the last sample's where none follow. The
// temperature is linear in time, so it is the temperature at the weighted mean time: a board
// at a constant temperature gets it exactly, whatever the CPU's rounding of the rates (the
// truth's rates differ in their last bits across CPUs, docs/reliability.md).
double swing_temperature_C(const BoardSpec& board, const MotionTruth& m,
                           const Eigen::VectorXd& sensed_dps, Eigen::Index begin) {
  const Eigen::Index n = sensed_dps.size();
  double t_mean_s = m.t_s[n - 1];
  if (begin < n) {
    double sw = 0.0, swt = 0.0, st = 0.0;
    for (Eigen::Index k = begin; k < n; ++k) {
      const double w = sensed_dps[k] * sensed_dps[k];
      sw += w;
      swt += w * m.t_s[k];
      st += m.t_s[k];
    }
    t_mean_s = sw > 0.0 ? swt / sw : st / static_cast<double>(n - begin);
  }
  return board.temperature_C + board.temperature_ramp_C_per_s * t_mean_s;
}

}  // namespace

GyroExpectation expected_gyro_calibration(const BoardSpec& board, int axis_index,
                                          const MotionTruth& m, const Eigen::Vector3d& pivot_I,
                                          double rest_drift_dps) {
  const RateGyro g(board, axis_index, m.rate_Hz);
  const auto& a = g.axis();
  const auto rest_n = static_cast<Eigen::Index>(
      std::clamp(std::floor(m.release_t_s * m.rate_Hz), 1.0, static_cast<double>(m.t_s.size())));
  const Eigen::VectorXd sensed = g.sensed_rate_dps(m);
  const double sensed_rest = sensed.head(rest_n).mean();
  // The temperature ramps linearly, so its mean over the hold is its value at mid-hold.
  const double dT = board.temperature_C + board.temperature_ramp_C_per_s * 0.5 * m.t_s[rest_n - 1] -
                    board.reference_temperature_C;
  GyroExpectation e;
  e.pivot_scale_at_reference_V_per_dps = a.scale_V_per_dps * g.sensing_vector().dot(pivot_I);
  e.swing_temperature_C = swing_temperature_C(board, m, sensed, rest_n);
  e.pivot_scale_V_per_dps =
      e.pivot_scale_at_reference_V_per_dps *
      (1.0 + 0.01 * a.scale_tc_pct_per_C * (e.swing_temperature_C - board.reference_temperature_C));
  e.rest_zero_rate_V =
      a.zero_rate_V + a.scale_V_per_dps * (sensed_rest + rest_drift_dps + a.bias_tc_dps_per_C * dT);
  return e;
}

PotStaticExpectation expected_pot_static(const Potentiometer& pot, const PotStaticSpec& spec) {
  PotStaticExpectation e;
  e.angles_deg = pot_static_angles_deg(spec);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const double a : e.angles_deg) {
    const double v = pot.static_V(a * core::kRadPerDeg);
    e.V.push_back(v);
    sx += a;
    sy += v;
    sxx += a * a;
    sxy += a * v;
  }
  const double n = static_cast<double>(e.angles_deg.size());
  const double den = n * sxx - sx * sx;
  e.fit_slope_V_per_deg = den > 0.0 ? (n * sxy - sx * sy) / den : 0.0;
  e.fit_intercept_V = n > 0 ? (sy - e.fit_slope_V_per_deg * sx) / n : 0.0;
  e.V_at_zero = pot.static_V(0.0);
  const double h = 1e-3;  // deg: a central difference of a smooth polynomial
  e.slope_V_per_deg_at_zero =
      (pot.static_V(h * core::kRadPerDeg) - pot.static_V(-h * core::kRadPerDeg)) / (2 * h);
  return e;
}

}  // namespace gyrorig::sensors
