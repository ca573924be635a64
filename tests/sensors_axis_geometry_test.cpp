// Rotations and sensing vectors: the rig's mounting convention, and misalignment and
// cross-axis giving exactly their configured projections.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sensors/sensors.hpp"

namespace gyrorig::sensors {
namespace {

TEST(AxisGeometry, DefaultMountingPutsBoardYOnThePivotAxis) {
  // rig_spec.hpp: mounting (-90, 0, 180) deg gives +y_I = +z_B, +z_I = +y_B, +x_I = -x_B.
  const Eigen::Matrix3d r = rotation_xyz_deg({-90.0, 0.0, 180.0});
  EXPECT_TRUE(r.col(1).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(r.col(0).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
}

TEST(AxisGeometry, BodyFixedSequenceOrder) {
  // Body-fixed x, then y, then z: the product Rx Ry Rz, as Simbody's BodyRotationSequence.
  const double a = 30.0, b = -50.0, c = 10.0, d = core::kPi / 180.0;
  const Eigen::Matrix3d want = (Eigen::AngleAxisd(a * d, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(b * d, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(c * d, Eigen::Vector3d::UnitZ()))
                                   .toRotationMatrix();
  EXPECT_TRUE(rotation_xyz_deg({a, b, c}).isApprox(want, 1e-14));
}

TEST(AxisGeometry, CrossAxisIsAdditiveAndExactlyTheFraction) {
  const Eigen::Vector3d s = sensing_vector(1, {2.0, 0.0, -0.5}, {0.0, 0.0, 0.0});
  EXPECT_EQ(s, Eigen::Vector3d(0.02, 1.0, -0.005));
}

TEST(AxisGeometry, MisalignmentRotatesTheAxis) {
  // The y axis turned by 2 deg about z leans -sin(2 deg) towards x.
  const Eigen::Vector3d s = sensing_vector(1, {0.0, 0.0, 0.0}, {0.0, 0.0, 2.0});
  EXPECT_NEAR(s.x(), -std::sin(2.0 * core::kPi / 180.0), 1e-15);
  EXPECT_NEAR(s.y(), std::cos(2.0 * core::kPi / 180.0), 1e-15);
  EXPECT_NEAR(s.z(), 0.0, 1e-15);
}

}  // namespace
}  // namespace gyrorig::sensors
