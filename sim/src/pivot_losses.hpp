#pragma once
// The pivot's losses, each optional: viscous (Simbody's MobilityLinearDamper), Coulomb bearing
// friction and quadratic air drag (Force::Custom). The torque laws are exposed for tests.
#include <Simbody.h>

#include "gyrorig/sim/rig_spec.hpp"

namespace gyrorig::sim {

// Coulomb friction regularised so the torque is smooth through omega = 0:
// -Tc * tanh(omega / omega_s). |omega| >> omega_s gives -Tc * sign(omega) (docs/physics.md).
double coulomb_torque_Nm(double coulomb_Nm, double smoothing_rad_s, double omega_rad_s);
// -k * omega * |omega|.
double air_drag_torque_Nm(double drag_Nms2_per_rad2, double omega_rad_s);

// Adds the losses whose parameter is non-zero to `forces`, acting on the pin of `arm`.
void add_pivot_losses(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& arm,
                      const PivotSpec& pivot);

}  // namespace gyrorig::sim
