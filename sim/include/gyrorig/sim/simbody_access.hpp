#pragma once
// Simbody-level access to a built RigModel, for C++17 code that draws or inspects it
// (renders/, sim tests). Everything else uses rig_model.hpp only. RigModel::simulate() never
// touches this system (each run builds its own copy), but Simbody 3.7 cannot realize one
// System to Stage::Dynamics or beyond from two threads at once: do that from one thread.
#include <Simbody.h>

#include <string>
#include <vector>

#include "gyrorig/sim/rig_model.hpp"

namespace gyrorig::sim {

// One body of the model: "arm" (the pinned body, frame B), "bob", each dead weight by its
// spec name (or "dead_weight_<i>"), "imu_board" (frame I) and "imu_bracket"; all but the arm
// are welded to it. Everything drawn is a decoration on one of these or on ground.
struct SimbodyBody {
  std::string name;
  SimTK::MobilizedBodyIndex index;
};

const SimTK::MultibodySystem& simbody_system(const RigModel& model);
const SimTK::SimbodyMatterSubsystem& simbody_matter(const RigModel& model);
const std::vector<SimbodyBody>& simbody_bodies(const RigModel& model);
// The pin (arm) body; its single q is theta, its u is theta dot.
const SimTK::MobilizedBody& simbody_arm(const RigModel& model);
// A state of the model at pin angle theta and rate omega, realized to Stage::Velocity.
SimTK::State state_at(const RigModel& model, double theta_rad, double omega_rad_s = 0.0);

}  // namespace gyrorig::sim
