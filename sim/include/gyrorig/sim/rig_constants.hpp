#pragma once

namespace gyrorig::sim {

// Derived constants of the built model (Simbody's combined mass properties).
struct RigConstants {
  double mass_kg = 0.0;                 // swinging mass
  double com_distance_m = 0.0;          // centre of mass from the pivot axis
  double inertia_pivot_kg_m2 = 0.0;     // about the pivot axis
  double gravity_effective_m_s2 = 0.0;  // g component in the swing plane (level error)
  double omega_n_rad_s = 0.0;           // sqrt(m g d / I)
  double zeta = 0.0;                    // c / (2 omega_n I), viscous part only
  double damped_period_s = 0.0;         // 2 pi / (omega_n sqrt(1 - zeta^2))
  double rest_angle_deg = 0.0;          // equilibrium under the level error
};

}  // namespace gyrorig::sim
