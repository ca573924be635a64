// simbody_access.hpp (sim/src/simbody_access.cpp): what renders/ relies on.
#include "gyrorig/sim/simbody_access.hpp"

#include <gtest/gtest.h>

namespace gyrorig::sim {
namespace {

TEST(SimbodyAccess, StateAtSetsThePinAndRealizesVelocity) {
  const RigModel model{RigSpec{}};
  const SimTK::State s = state_at(model, 0.25, -1.5);
  EXPECT_EQ(s.getSystemStage(), SimTK::Stage::Velocity);
  EXPECT_EQ(simbody_arm(model).getOneQ(s, 0), 0.25);
  EXPECT_EQ(simbody_arm(model).getOneU(s, 0), -1.5);
  // The arm's frame B is turned by theta about z.
  const SimTK::Rotation& R = simbody_arm(model).getBodyRotation(s);
  EXPECT_NEAR(R[0][0], std::cos(0.25), 1e-15);
  EXPECT_NEAR(R[1][0], std::sin(0.25), 1e-15);
  EXPECT_NEAR(simbody_arm(model).getBodyAngularVelocity(s)[2], -1.5, 1e-15);
}

TEST(SimbodyAccess, ExposesTheModelsOwnSystem) {
  const RigModel model{RigSpec{}};
  EXPECT_EQ(simbody_system(model).getMatterSubsystem().getMySubsystemIndex(),
            simbody_matter(model).getMySubsystemIndex());
  EXPECT_EQ(simbody_parts(model).front().name, "arm");
  EXPECT_EQ(simbody_parts(model).front().body, simbody_arm(model).getMobilizedBodyIndex());
  EXPECT_TRUE(simbody_system(model).systemTopologyHasBeenRealized());
}

TEST(SimbodyAccess, APartsPoseIsItsBodysPoseComposedWithItsPlacement) {
  const RigModel model{RigSpec{}};
  const SimTK::State s = state_at(model, -0.6);
  for (const SimbodyPart& part : simbody_parts(model)) {
    const SimTK::Transform X_GP = part_pose(model, part, s);
    const SimTK::Transform want = simbody_arm(model).getBodyTransform(s) * part.X_BP;
    EXPECT_LT((X_GP.p() - want.p()).norm(), 1e-16) << part.name;
    EXPECT_LT((X_GP.R().asMat33() - want.R().asMat33()).norm(), 1e-16) << part.name;
  }
  // The bob hangs d below the pivot along the arm: R(theta) (0, -d, 0).
  const SimTK::Vec3 bob = part_pose(model, simbody_parts(model)[1], s).p();
  EXPECT_NEAR(bob[0], RigSpec{}.bob.distance_m * std::sin(-0.6), 1e-15);
  EXPECT_NEAR(bob[1], -RigSpec{}.bob.distance_m * std::cos(-0.6), 1e-15);
}

}  // namespace
}  // namespace gyrorig::sim
