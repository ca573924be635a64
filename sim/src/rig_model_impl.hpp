#pragma once
// The Simbody side of RigModel: private to sim/ (and its tests through simbody_access.hpp).
#include <Simbody.h>

#include <optional>
#include <string>
#include <vector>

#include "gyrorig/sim/rig_model.hpp"
#include "gyrorig/sim/simbody_access.hpp"
#include "pivot_losses.hpp"

namespace gyrorig::sim {

struct RigModel::Impl {
  Impl(const RigSpec& spec, double stopper_deg);
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  RigSpec spec;
  double stopper_deg;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBodyIndex arm_index;
  std::vector<SimbodyPart> parts;     // every part of the pendulum, arm first
  SimTK::Vec3 gravity_G;              // gravity in ground, level error applied
  std::optional<PinCoulomb> coulomb;  // none without Coulomb friction
  ImuGeometry imu;
  RigConstants constants;

  const SimTK::MobilizedBody& arm() const { return matter.getMobilizedBody(arm_index); }
};

}  // namespace gyrorig::sim
