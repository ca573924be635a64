#pragma once
// Appending rows to a TruthTrace: the pin's motion, with the IMU columns computed from it
// by the trace's own board geometry.
#include "gyrorig/sim/truth_trace.hpp"
#include "hermite.hpp"

namespace gyrorig::sim {

inline void reserve_rows(TruthTrace& trace, std::size_t n) {
  trace.t_s.reserve(n);
  trace.theta_rad.reserve(n);
  trace.omega_rad_s.reserve(n);
  trace.alpha_rad_s2.reserve(n);
  trace.imu_w_I_rad_s.reserve(n);
  trace.imu_f_I_m_s2.reserve(n);
}

inline void push_row(TruthTrace& trace, double t, const Motion& q) {
  trace.t_s.push_back(t);
  trace.theta_rad.push_back(q.q);
  trace.omega_rad_s.push_back(q.u);
  trace.alpha_rad_s2.push_back(q.a);
  const ImuMotion imu = imu_motion(trace.imu_geometry, q.q, q.u, q.a);
  trace.imu_w_I_rad_s.push_back(imu.w_I_rad_s);
  trace.imu_f_I_m_s2.push_back(imu.f_I_m_s2);
}

}  // namespace gyrorig::sim
