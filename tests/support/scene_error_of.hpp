#pragma once
#include <string>

#include "gyrorig/scene/scene_error.hpp"

namespace gyrorig::testing {

// The one-line message of the SceneError that `f` throws, or "(no error)".
template <class F>
std::string scene_error_of(F&& f) {
  try {
    f();
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace gyrorig::testing
