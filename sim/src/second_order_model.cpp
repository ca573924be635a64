#include "gyrorig/sim/second_order_model.hpp"

#include "gyrorig/core/units.hpp"

namespace gyrorig::sim {

core::SecondOrderModel second_order_model(const RigConstants& rig, double release_rad) {
  return core::SecondOrderModel(rig.omega_n_rad_s, rig.zeta, release_rad,
                                rig.rest_angle_deg * core::kPi / 180.0);
}

}  // namespace gyrorig::sim
