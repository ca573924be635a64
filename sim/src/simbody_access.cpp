#include "gyrorig/sim/simbody_access.hpp"

#include "rig_model_impl.hpp"

namespace gyrorig::sim {

const SimTK::MultibodySystem& simbody_system(const RigModel& model) { return model.impl().system; }

const SimTK::SimbodyMatterSubsystem& simbody_matter(const RigModel& model) {
  return model.impl().matter;
}

const std::vector<SimbodyPart>& simbody_parts(const RigModel& model) { return model.impl().parts; }

SimTK::Transform part_pose(const RigModel& model, const SimbodyPart& part,
                           const SimTK::State& state) {
  return model.impl().matter.getMobilizedBody(part.body).getBodyTransform(state) * part.X_BP;
}

const SimTK::MobilizedBody& simbody_arm(const RigModel& model) { return model.impl().arm(); }

SimTK::State state_at(const RigModel& model, double theta_rad, double omega_rad_s) {
  const auto& impl = model.impl();
  SimTK::State s = impl.system.getDefaultState();
  impl.arm().setOneQ(s, 0, theta_rad);
  impl.arm().setOneU(s, 0, omega_rad_s);
  impl.system.realize(s, SimTK::Stage::Velocity);
  return s;
}

}  // namespace gyrorig::sim
