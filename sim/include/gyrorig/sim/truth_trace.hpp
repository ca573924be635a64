#pragma once
#include <array>
#include <vector>

namespace gyrorig::sim {

// Ground truth sampled on a uniform grid t_s[k] = k / rate_Hz, from the start of the
// recording (the rest period at the stopper comes first; release at release_t_s).
struct TruthTrace {
  double rate_Hz = 0.0;
  double release_t_s = 0.0;
  std::vector<double> t_s;
  std::vector<double> theta_rad;     // pin angle from the hanging rest position (see rig_spec)
  std::vector<double> omega_rad_s;   // theta dot
  std::vector<double> alpha_rad_s2;  // theta double dot
  // IMU board frame I (rig_spec.hpp): angular velocity of the board in ground, expressed in I,
  // and specific force (acceleration minus gravity) at the board centre, expressed in I.
  std::vector<std::array<double, 3>> imu_w_I_rad_s;
  std::vector<std::array<double, 3>> imu_f_I_m_s2;

  std::size_t size() const { return t_s.size(); }
};

}  // namespace gyrorig::sim
