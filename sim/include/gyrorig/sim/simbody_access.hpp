#pragma once
// Simbody-level access to a built RigModel, for C++17 code that draws or inspects it
// (renders/, sim tests). Everything else uses rig_model.hpp only.
#include <Simbody.h>

#include "gyrorig/sim/rig_model.hpp"

namespace gyrorig::sim {

const SimTK::MultibodySystem& simbody_system(const RigModel& model);
const SimTK::SimbodyMatterSubsystem& simbody_matter(const RigModel& model);
// A state of the model at pin angle theta and rate omega, realized to Stage::Velocity.
SimTK::State state_at(const RigModel& model, double theta_rad, double omega_rad_s = 0.0);

}  // namespace gyrorig::sim
