#include <algorithm>

#include "gyrorig/core/error.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "validation.hpp"

namespace gyrorig::sensors {

Accelerometer::Accelerometer(const BoardSpec& board, int axis_index, double rate_Hz)
    : axis_(detail::axis_at(board.accel.axes, axis_index, "board.accel.axes")),
      rate_Hz_(rate_Hz),
      lpf_(axis_.lpf, rate_Hz, detail::accel_axis_path(axis_) + ".lpf") {
  detail::validate_accel_axis(axis_, detail::accel_axis_path(axis_));
  name_ = board.name + "_accel_" + axis_.output;
  sense_ =
      sensors::sensing_vector(axis_.sense_axis, axis_.cross_axis_pct, board.accel.misalignment_deg);
}

Eigen::VectorXd Accelerometer::ideal_V(const MotionTruth& m) const {
  return (axis_.zero_g_V +
          axis_.scale_V_per_g / kStandardGravity_m_s2 * m.f_I_m_s2.col(axis_.sense_axis).array())
      .matrix();
}

AnalogOutput Accelerometer::measure(const MotionTruth& m, std::uint64_t seed) const {
  return measure(m, seed, name_);
}

AnalogOutput Accelerometer::measure(const MotionTruth& m, std::uint64_t seed,
                                    const std::string& stream) const {
  AnalogOutput out;
  Eigen::VectorXd a = m.f_I_m_s2 * (sense_ / kStandardGravity_m_s2);
  {
    core::RandomStream white(seed, stream, "white");
    add_white_noise(a, axis_.noise_density_g_per_rtHz, rate_Hz_, white);
  }
  const double range = axis_.range_g;
  out.V.resize(a.size());
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    out.V[k] = std::clamp(axis_.zero_g_V + axis_.scale_V_per_g * std::clamp(a[k], -range, range),
                          axis_.rail_low_V, axis_.rail_high_V);
  }
  lpf_.apply(out.V);
  return out;
}

}  // namespace gyrorig::sensors
