#pragma once
#include <array>
#include <vector>

#include "gyrorig/sim/imu_kinematics.hpp"

namespace gyrorig::sim {

// Ground truth sampled on a uniform grid t_s[k] = k / rate_Hz, from the start of the
// recording (the rest period at the stopper comes first; release at release_t_s).
struct TruthTrace {
  double rate_Hz = 0.0;
  double release_t_s = 0.0;
  // When the swing stopped: the time of the first peak whose amplitude about the rest angle
  // fell below the trial's stop_amplitude_deg, or where Coulomb friction made the arm stick
  // (the release itself if it never left the stopper), or release + max_duration_s if neither
  // happened (stopped_by_amplitude false). The trace runs on post_stop_s beyond it.
  double stop_t_s = 0.0;
  bool stopped_by_amplitude = false;
  std::vector<double> t_s;
  std::vector<double> theta_rad;     // pin angle from the hanging rest position (see rig_spec)
  std::vector<double> omega_rad_s;   // theta dot
  std::vector<double> alpha_rad_s2;  // theta double dot
  // IMU board frame I (rig_spec.hpp): angular velocity of the board in ground, expressed in I,
  // and specific force (acceleration minus gravity) at the board centre, expressed in I.
  std::vector<std::array<double, 3>> imu_w_I_rad_s;
  std::vector<std::array<double, 3>> imu_f_I_m_s2;
  // The board placement these were computed with, so resample() can recompute them exactly.
  ImuGeometry imu_geometry;
  // False for the rate table's board (rate_table.hpp), whose columns do not follow from the
  // pin angle by imu_geometry: resample() then only takes samples on the trace's own times.
  bool imu_on_pendulum = true;

  std::size_t size() const { return t_s.size(); }
};

}  // namespace gyrorig::sim
