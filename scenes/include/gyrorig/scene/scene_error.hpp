#pragma once
// Kept while the tree moves to core::InputError, the one error type for bad input.
#include "gyrorig/core/error.hpp"

namespace gyrorig::scene {

using SceneError = core::InputError;

}  // namespace gyrorig::scene
