#include "gyrorig/renders/frame_scene.hpp"

#include <Simbody.h>
#include <gtest/gtest.h>

namespace gyrorig::renders {
namespace {

Pose from(const SimTK::Transform& X) {
  Pose p;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.R[3 * i + j] = X.R()[i][j];
    p.p[static_cast<std::size_t>(i)] = X.p()[i];
  }
  return p;
}

TEST(FrameScene, PoseAlgebraMatchesSimbodysTransforms) {
  const SimTK::Transform A(SimTK::Rotation(SimTK::BodyRotationSequence, 0.3, SimTK::XAxis, -0.7,
                                           SimTK::YAxis, 1.1, SimTK::ZAxis),
                           SimTK::Vec3(0.1, -0.2, 0.3));
  const SimTK::Transform B(SimTK::Rotation(0.9, SimTK::YAxis), SimTK::Vec3(-0.4, 0.05, 0.2));
  const SimTK::Vec3 v(0.7, -0.3, 0.25);
  const Pose a = from(A), b = from(B);
  const Pose ab = a * b;
  const SimTK::Transform AB = A * B;
  const SimTK::Vec3 w = AB * v;
  const SimTK::Vec3 r = AB.R() * v;
  const auto got_w = ab.apply({v[0], v[1], v[2]});
  const auto got_r = ab.rotate({v[0], v[1], v[2]});
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got_w[static_cast<std::size_t>(i)], w[i], 1e-15);
    EXPECT_NEAR(got_r[static_cast<std::size_t>(i)], r[i], 1e-15);
  }
}

}  // namespace
}  // namespace gyrorig::renders
