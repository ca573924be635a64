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
  EXPECT_EQ(simbody_bodies(model).front().name, "arm");
  EXPECT_EQ(simbody_bodies(model).front().index, simbody_arm(model).getMobilizedBodyIndex());
  EXPECT_TRUE(simbody_system(model).systemTopologyHasBeenRealized());
}

}  // namespace
}  // namespace gyrorig::sim
