#include <algorithm>
#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "validation.hpp"

namespace gyrorig::sensors {

// The cubic that gives a best-straight-line nonlinearity of p % of full scale: deviation
// k FS u^3 (u = rate / FS) minus its least-squares line over [-1, 1] (0.6 u) peaks at
// 0.4 k FS, so k = p / 100 / 0.4; the slope at zero rate stays the as-built sensitivity.
double cubic_coefficient_per_dps2(const GyroAxisSpec& a) {
  return 0.01 * a.nonlinearity_pct_fs / 0.4 / (a.full_scale_dps * a.full_scale_dps);
}

RateGyro::RateGyro(const BoardSpec& board, int axis_index, double rate_Hz)
    : axis_(detail::axis_at(board.gyro.axes, axis_index, "board.gyro.axes")),
      rate_Hz_(rate_Hz),
      temperature_C_(board.temperature_C),
      ramp_C_per_s_(board.temperature_ramp_C_per_s),
      reference_C_(board.reference_temperature_C),
      lpf_(axis_.lpf, rate_Hz, detail::gyro_axis_path(axis_) + ".lpf") {
  detail::validate_gyro_axis(axis_, detail::gyro_axis_path(axis_));
  static const char* const kAxis[] = {"x", "y", "z"};
  name_ = board.name + "_gyro_" + axis_.output;
  noise_name_ = board.name + "_gyro_" + kAxis[axis_.sense_axis];
  sense_ =
      sensors::sensing_vector(axis_.sense_axis, axis_.cross_axis_pct, board.gyro.misalignment_deg);
  const auto& gs = axis_.g_sensitivity_dps_per_g;
  g_sens_I_ = rotation_xyz_deg(board.gyro.misalignment_deg) * Eigen::Vector3d(gs[0], gs[1], gs[2]) /
              kStandardGravity_m_s2;
  bank_ = flicker_bank(axis_.bias_instability_dps, axis_.bias_instability_tau_min_s,
                       axis_.bias_instability_tau_max_s);
}

Eigen::VectorXd RateGyro::ideal_V(const MotionTruth& m) const {
  return (axis_.zero_rate_V +
          axis_.scale_V_per_dps * kDegPerRad * m.w_I_rad_s.col(axis_.sense_axis).array())
      .matrix();
}

Eigen::VectorXd RateGyro::sensed_rate_dps(const MotionTruth& m) const {
  Eigen::VectorXd r = m.w_I_rad_s * (sense_ * kDegPerRad);
  if (!g_sens_I_.isZero(0.0)) r += m.f_I_m_s2 * g_sens_I_;
  return r;
}

AnalogOutput RateGyro::measure(const MotionTruth& m, std::uint64_t seed) const {
  const Eigen::Index n = m.t_s.size();
  AnalogOutput out;
  Eigen::VectorXd r = sensed_rate_dps(m);
  {
    core::RandomStream bias(seed, noise_name_, "bias_instability");
    core::RandomStream walk(seed, noise_name_, "rate_random_walk");
    out.drift =
        slow_bias(bank_, axis_.rate_random_walk_dps_per_rts, rate_Hz_, n,
                  slow_noise_decimation(rate_Hz_, axis_.bias_instability_tau_min_s), bias, walk);
  }
  r += out.drift;
  {
    core::RandomStream white(seed, noise_name_, "white");
    add_white_noise(r, axis_.noise_density_dps_per_rtHz, rate_Hz_, white);
  }
  const double k3 = cubic_coefficient_per_dps2(axis_);
  const double sat = axis_.saturation_dps;
  const double half_asymmetry = 0.5e-6 * axis_.scale_asymmetry_ppm;
  const bool thermal = axis_.bias_tc_dps_per_C != 0.0 || axis_.scale_tc_pct_per_C != 0.0;
  out.V.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    double rate = r[k];
    double scale = axis_.scale_V_per_dps;
    if (thermal) {
      const double dT = temperature_C_ + ramp_C_per_s_ * m.t_s[k] - reference_C_;
      rate += axis_.bias_tc_dps_per_C * dT;
      scale *= 1.0 + 0.01 * axis_.scale_tc_pct_per_C * dT;
    }
    rate += k3 * rate * rate * rate;
    rate *= rate >= 0.0 ? 1.0 + half_asymmetry : 1.0 - half_asymmetry;
    rate = std::clamp(rate, -sat, sat);
    out.V[k] = std::clamp(axis_.zero_rate_V + scale * rate, axis_.rail_low_V, axis_.rail_high_V);
  }
  lpf_.apply(out.V);
  return out;
}

}  // namespace gyrorig::sensors
