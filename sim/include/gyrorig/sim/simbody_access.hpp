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

// One part of the pendulum: "arm" (the bar; its frame P at the bar's centre), "bob", each dead
// weight by its spec name (or "dead_weight_<i>"), "imu_board" (frame I) and "imu_bracket".
// Welded parts move as one rigid body, so all of them ride on the pinned body (frame B) with
// their combined mass properties; each keeps its placement X_BP there and its decoration.
// Everything drawn is a decoration on that body or on ground.
struct SimbodyPart {
  std::string name;
  SimTK::MobilizedBodyIndex body;  // the mobilized body that carries the part
  SimTK::Transform X_BP;           // the part's frame P (origin at its centre) in that body's
};

const SimTK::MultibodySystem& simbody_system(const RigModel& model);
const SimTK::SimbodyMatterSubsystem& simbody_matter(const RigModel& model);
const std::vector<SimbodyPart>& simbody_parts(const RigModel& model);
// The part's frame in ground, X_GP, in a state realized to Stage::Position.
SimTK::Transform part_pose(const RigModel& model, const SimbodyPart& part,
                           const SimTK::State& state);
// The pin (arm) body; its single q is theta, its u is theta dot.
const SimTK::MobilizedBody& simbody_arm(const RigModel& model);
// A state of the model at pin angle theta and rate omega, realized to Stage::Velocity.
SimTK::State state_at(const RigModel& model, double theta_rad, double omega_rad_s = 0.0);

}  // namespace gyrorig::sim
