#pragma once
// Simbody's decorative geometry as a plain frame scene. Only declarations of the two Simbody
// classes appear here, so the header compiles as C++17 and C++20; callers that hold a System
// already include Simbody.
#include "gyrorig/renders/frame_scene.hpp"

namespace SimTK {
class MultibodySystem;
class State;
}  // namespace SimTK

namespace gyrorig::renders {

// Every decoration the system generates for `state` (one calcDecorativeGeometryAndAppend
// per stage from Topology up to the state's stage), each placed in ground as X_GB * X_BD
// with its scale, colour, opacity and representation. `state` must be realized to at least
// Stage::Position. Hidden decorations are left out; text is counted, not drawn.
FrameScene walk_decorations(const SimTK::MultibodySystem& system, const SimTK::State& state);

}  // namespace gyrorig::renders
