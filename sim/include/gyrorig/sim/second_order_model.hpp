#pragma once
// The paper's linear model (core/second_order.hpp) with the constants of the built rig.
#include "gyrorig/core/second_order.hpp"
#include "gyrorig/sim/rig_constants.hpp"

namespace gyrorig::sim {

// omega_n^2 = m g d / I_pivot and 2 omega_n zeta = c / I_pivot from the built model, about
// its rest angle, released from release_rad.
core::SecondOrderModel second_order_model(const RigConstants& rig, double release_rad);

}  // namespace gyrorig::sim
