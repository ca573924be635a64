#include "gyrorig/sim/imu_kinematics.hpp"

#include <cmath>

namespace gyrorig::sim {

ImuMotion imu_motion(const ImuGeometry& geometry, double theta_rad, double omega_rad_s,
                     double alpha_rad_s2) {
  // Work in B, which turns about z_G = z_B by theta. For a point fixed in B,
  // a = alpha z x p + omega z x (omega z x p) expressed in B has the same form as in G.
  const auto& p = geometry.p_BI_m;
  const double w2 = omega_rad_s * omega_rad_s;
  const std::array<double, 3> a_B{-alpha_rad_s2 * p[1] - w2 * p[0], alpha_rad_s2 * p[0] - w2 * p[1],
                                  0.0};
  // g_B = R_GB^T g_G with R_GB a rotation by theta about z.
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  const auto& g = geometry.gravity_G_m_s2;
  const std::array<double, 3> g_B{c * g[0] + s * g[1], -s * g[0] + c * g[1], g[2]};
  const std::array<double, 3> f_B{a_B[0] - g_B[0], a_B[1] - g_B[1], a_B[2] - g_B[2]};

  // v_I = R_BI^T v_B; the body's angular velocity is omega along z_B.
  const auto& R = geometry.R_BI;
  ImuMotion m{};
  for (int i = 0; i < 3; ++i) {
    m.w_I_rad_s[i] = R[6 + i] * omega_rad_s;
    m.f_I_m_s2[i] = R[i] * f_B[0] + R[3 + i] * f_B[1] + R[6 + i] * f_B[2];
  }
  return m;
}

}  // namespace gyrorig::sim
