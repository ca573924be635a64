// The exact kinematic relation for the IMU (sim/src/imu_kinematics.cpp) against Simbody's own
// calculation for the board's frame at arbitrary states.
#include "gyrorig/sim/imu_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "gyrorig/sim/simbody_access.hpp"

namespace gyrorig::sim {
namespace {

const SimbodyPart& board_of(const RigModel& model) {
  for (const auto& p : simbody_parts(model)) {
    if (p.name == "imu_board") return p;
  }
  throw std::logic_error("no imu_board");
}

void check_against_simbody(const RigSpec& spec) {
  const RigModel model(spec);
  const auto& sys = simbody_system(model);
  const SimbodyPart& board = board_of(model);
  const auto& body = simbody_matter(model).getMobilizedBody(board.body);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> th(-3.0, 3.0), w(-6.0, 6.0);
  for (int i = 0; i < 50; ++i) {
    SimTK::State s = state_at(model, th(rng), w(rng));
    sys.realize(s, SimTK::Stage::Acceleration);
    const double q = simbody_arm(model).getOneQ(s, 0);
    const double u = simbody_arm(model).getOneU(s, 0);
    const double a = simbody_arm(model).getOneUDot(s, 0);
    const ImuMotion m = imu_motion(model.imu_geometry(), q, u, a);
    // Simbody: the board's frame I on the body that carries it; that body's angular velocity
    // and the acceleration of I's origin as a station of it, in ground, re-expressed in I;
    // minus gravity for the specific force.
    const SimTK::Rotation R_GI = part_pose(model, board, s).R();
    const SimTK::Vec3 w_I = ~R_GI * body.getBodyAngularVelocity(s);
    // Gravity in the rig frame, from the spec: R_WG = Rx(tilt_x) Rz(tilt_z), g_G = R_WG^T g_W.
    const double ta = spec.environment.tilt_x_deg * SimTK::Pi / 180;
    const double tb = spec.environment.tilt_z_deg * SimTK::Pi / 180;
    const double g = spec.environment.gravity_m_s2;
    const SimTK::Vec3 gravity(-g * std::cos(ta) * std::sin(tb), -g * std::cos(ta) * std::cos(tb),
                              g * std::sin(ta));
    const SimTK::Vec3 a_G = body.findStationAccelerationInGround(s, board.X_BP.p());
    const SimTK::Vec3 f_I = ~R_GI * (a_G - gravity);
    for (int k = 0; k < 3; ++k) {
      // Both are a few products of numbers of order 10: agreement to rounding.
      EXPECT_NEAR(m.w_I_rad_s[k], w_I[k], 1e-12);
      EXPECT_NEAR(m.f_I_m_s2[k], f_I[k], 1e-9);
    }
  }
}

TEST(ImuKinematics, MatchesSimbodyOnTheDefaultRig) { check_against_simbody(RigSpec{}); }

TEST(ImuKinematics, MatchesSimbodyWithOddMountingAndLevelError) {
  RigSpec s;
  s.imu.mounting_rpy_deg = {17.0, -33.0, 61.0};
  s.imu.offset_z_m = -0.04;
  s.imu.distance_m = 0.21;
  s.environment.tilt_x_deg = 4.0;
  s.environment.tilt_z_deg = -2.5;
  s.environment.gravity_m_s2 = 9.79;
  check_against_simbody(s);
}

TEST(ImuKinematics, AtRestTheBoardFeelsOnlyGravity) {
  ImuGeometry g;
  g.p_BI_m = {0.0, -0.3, 0.02};
  const ImuMotion m = imu_motion(g, 0.0, 0.0, 0.0);
  EXPECT_EQ(m.w_I_rad_s, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(m.f_I_m_s2, (std::array<double, 3>{0, 9.81, 0}));  // up, against gravity
  // Spinning at the bottom: centripetal 0.3 w^2 towards the pivot (+y) adds to it.
  const ImuMotion spin = imu_motion(g, 0.0, 2.0, 0.0);
  EXPECT_NEAR(spin.f_I_m_s2[1], 9.81 + 0.3 * 4.0, 1e-15);
  EXPECT_EQ(spin.w_I_rad_s[2], 2.0);
}

}  // namespace
}  // namespace gyrorig::sim
