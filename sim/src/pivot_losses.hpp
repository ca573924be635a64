#pragma once
// The pivot's losses, each optional: viscous (Simbody's MobilityLinearDamper), Coulomb bearing
// friction and quadratic air drag (Force::Custom). The torque laws are exposed for tests.
#include <Simbody.h>

#include <optional>

#include "gyrorig/sim/rig_spec.hpp"

namespace gyrorig::sim {

// Exact (unregularised) Coulomb friction while the pin slips: -Tc * slip_sign, where slip_sign
// (+1 or -1) is the direction of the current slip phase. 0 takes sign(omega) instead, the
// kinetic torque of the pin's own speed, none at rest. Sticking is the trial's business
// (rig_model.cpp, docs/physics.md), not this law's.
double coulomb_torque_Nm(double coulomb_Nm, int slip_sign, double omega_rad_s);
// -k * omega * |omega|.
double air_drag_torque_Nm(double drag_Nms2_per_rad2, double omega_rad_s);

// The Coulomb torque on the pin, as two force elements: the kinetic law of the pin's own
// speed (enabled by default, for states set up by hand) and a constant torque that the trial
// switches to for each slip phase, -Tc * slip held fixed through the phase, so the torque
// stays smooth up to and past the reversal that ends it (the trial localises that) and an
// explicit integrator keeps its long steps; a sign(omega) law would jump inside a step at
// every turning point. Both switches are Simbody's own per-State settings (enable/disable,
// setForce): a discrete variable allocated from this code crashed Debian's Simbody 3.7 in
// realizeTopology (ListOfDependents::notePrerequisiteChange, simbody issue #701).
class PinCoulomb {
 public:
  PinCoulomb(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& arm,
             double coulomb_Nm);

  double coulomb_Nm() const { return coulomb_Nm_; }
  // +1 or -1 while a slip phase holds the direction, 0 for the kinetic law.
  int slip_sign(const SimTK::State& state) const;
  // Invalidates the state's Instance stage: a running integrator must be re-initialised.
  void set_slip_sign(SimTK::State& state, int slip) const;
  // The trial's switch: the held torque -Tc * slip with the kinetic law off, and slip 0 holding
  // none (the arm at rest, where what static friction does is the trial's business; the
  // kinetic law's torque there is none as well). Only the first call on a State switches the
  // elements (its Instance stage); later ones set the held value, which invalidates Dynamics
  // only, so the realizations at each turning point start there.
  void hold(SimTK::State& state, int slip) const;

 private:
  double coulomb_Nm_;
  SimTK::Force::Custom kinetic_;
  SimTK::Force::MobilityConstantForce held_;
};

// Adds the losses whose parameter is non-zero to `forces`, acting on the pin of `arm`.
// Returns the Coulomb friction's handle when coulomb_Nm is not 0.
std::optional<PinCoulomb> add_pivot_losses(SimTK::GeneralForceSubsystem& forces,
                                           const SimTK::MobilizedBody& arm, const PivotSpec& pivot);

}  // namespace gyrorig::sim
