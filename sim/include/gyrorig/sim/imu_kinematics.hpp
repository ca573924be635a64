#pragma once
// What an IMU rigidly fixed to the arm feels, from the pin's motion alone. The arm turns about
// the ground z axis only, so the board's angular velocity and the acceleration of its centre
// follow exactly from theta, theta dot and theta double dot (docs/physics.md); the sim tests
// check this against Simbody's own kinematics at arbitrary states. Plain C++, no Simbody.
#include <array>

namespace gyrorig::sim {

// The board's fixed placement on the arm and the gravity it sits in, taken from the built
// Simbody model.
struct ImuGeometry {
  std::array<double, 3> p_BI_m{0.0, 0.0, 0.0};  // board centre from B's origin, in B
  // Board orientation in B, row-major: R_BI[3 * r + c]; column c is board axis c in B.
  std::array<double, 9> R_BI{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  std::array<double, 3> gravity_G_m_s2{0.0, -9.81, 0.0};  // gravity in ground (level error)
};

struct ImuMotion {
  std::array<double, 3> w_I_rad_s;  // angular velocity of the board in ground, expressed in I
  std::array<double, 3> f_I_m_s2;   // specific force (acceleration minus gravity), in I
};

ImuMotion imu_motion(const ImuGeometry& geometry, double theta_rad, double omega_rad_s,
                     double alpha_rad_s2);

}  // namespace gyrorig::sim
