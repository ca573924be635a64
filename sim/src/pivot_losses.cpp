#include "pivot_losses.hpp"

#include <cmath>

namespace gyrorig::sim {

double coulomb_torque_Nm(double coulomb_Nm, int slip_sign, double omega_rad_s) {
  if (slip_sign != 0) return -coulomb_Nm * slip_sign;
  if (omega_rad_s == 0.0) return 0.0;
  return omega_rad_s > 0.0 ? -coulomb_Nm : coulomb_Nm;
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
SimTK::Force::Custom add_pin_torque(SimTK::GeneralForceSubsystem& forces,
                                    const SimTK::MobilizedBody& arm, Law law) {
  // Force::Custom takes ownership of the implementation.
  return SimTK::Force::Custom(forces, new PinRateTorque<Law>(arm, law));
}

}  // namespace

PinCoulomb::PinCoulomb(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& arm,
                       double coulomb_Nm)
    : coulomb_Nm_(coulomb_Nm),
      kinetic_(add_pin_torque(
          forces, arm, [coulomb_Nm](double w) { return coulomb_torque_Nm(coulomb_Nm, 0, w); })),
      held_(forces, arm, SimTK::MobilizerUIndex(0), 0.0) {
  held_.setDisabledByDefault(true);
}

int PinCoulomb::slip_sign(const SimTK::State& state) const {
  if (held_.isDisabled(state)) return 0;
  const double held = held_.getForce(state);
  if (held == 0.0) return 0;
  return held < 0.0 ? 1 : -1;
}

void PinCoulomb::set_slip_sign(SimTK::State& state, int slip) const {
  if (slip == 0) {
    held_.disable(state);
    kinetic_.enable(state);
    return;
  }
  kinetic_.disable(state);
  held_.setForce(state, coulomb_torque_Nm(coulomb_Nm_, slip, 0.0));
  held_.enable(state);
}

void PinCoulomb::hold(SimTK::State& state, int slip) const {
  if (held_.isDisabled(state)) {
    kinetic_.disable(state);
    held_.enable(state);
  }
  held_.setForce(state, slip == 0 ? 0.0 : coulomb_torque_Nm(coulomb_Nm_, slip, 0.0));
}

std::optional<PinCoulomb> add_pivot_losses(SimTK::GeneralForceSubsystem& forces,
                                           const SimTK::MobilizedBody& arm,
                                           const PivotSpec& pivot) {
  if (pivot.viscous_Nms_per_rad > 0.0) {
    SimTK::Force::MobilityLinearDamper(forces, arm, SimTK::MobilizerUIndex(0),
                                       pivot.viscous_Nms_per_rad);
  }
  std::optional<PinCoulomb> coulomb;
  if (pivot.coulomb_Nm > 0.0) coulomb.emplace(forces, arm, pivot.coulomb_Nm);
  if (pivot.air_drag_Nms2_per_rad2 > 0.0) {
    const double k = pivot.air_drag_Nms2_per_rad2;
    add_pin_torque(forces, arm, [k](double w) { return air_drag_torque_Nm(k, w); });
  }
  return coulomb;
}

}  // namespace gyrorig::sim
