#pragma once
#include <string>

#include "gyrorig/core/error.hpp"

namespace gyrorig::testing {

// The one-line message of the core::InputError that `f` throws, or "(no error)".
template <class F>
std::string scene_error_of(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace gyrorig::testing
