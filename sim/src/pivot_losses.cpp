#include "pivot_losses.hpp"

#include <cmath>

namespace gyrorig::sim {

double coulomb_torque_Nm(double coulomb_Nm, double smoothing_rad_s, double omega_rad_s) {
  return -coulomb_Nm * std::tanh(omega_rad_s / smoothing_rad_s);
}

double air_drag_torque_Nm(double drag_Nms2_per_rad2, double omega_rad_s) {
  return -drag_Nms2_per_rad2 * omega_rad_s * std::abs(omega_rad_s);
}

namespace {

// A torque on the pin that depends on the pin rate only; dissipative, so no potential energy.
template <class Law>
class PinRateTorque : public SimTK::Force::Custom::Implementation {
 public:
  PinRateTorque(const SimTK::MobilizedBody& arm, Law law) : arm_(arm), law_(law) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
    arm_.applyOneMobilityForce(state, 0, law_(arm_.getOneU(state, 0)), mobility_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::MobilizedBody arm_;
  Law law_;
};

template <class Law>
void add_pin_torque(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& arm,
                    Law law) {
  // Force::Custom takes ownership of the implementation.
  SimTK::Force::Custom(forces, new PinRateTorque<Law>(arm, law));
}

}  // namespace

void add_pivot_losses(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& arm,
                      const PivotSpec& pivot) {
  if (pivot.viscous_Nms_per_rad > 0.0) {
    SimTK::Force::MobilityLinearDamper(forces, arm, SimTK::MobilizerUIndex(0),
                                       pivot.viscous_Nms_per_rad);
  }
  if (pivot.coulomb_Nm > 0.0) {
    const double tc = pivot.coulomb_Nm, ws = pivot.coulomb_smoothing_rad_s;
    add_pin_torque(forces, arm, [tc, ws](double w) { return coulomb_torque_Nm(tc, ws, w); });
  }
  if (pivot.air_drag_Nms2_per_rad2 > 0.0) {
    const double k = pivot.air_drag_Nms2_per_rad2;
    add_pin_torque(forces, arm, [k](double w) { return air_drag_torque_Nm(k, w); });
  }
}

}  // namespace gyrorig::sim
