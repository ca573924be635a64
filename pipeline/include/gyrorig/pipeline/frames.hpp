#pragma once
// What the camera would see of a trial, without GL: per frame time, the true pendulum state,
// the scene the renderer draws (renders' FrameScene: the model's decorations and the camera's
// items) and the markers' true positions. Drawing the pixels is renders_gl's job (app/,
// python/); a validation can compare a tracker's angle with theta_rad here.
#include <vector>

#include "gyrorig/pipeline/physics.hpp"
#include "gyrorig/renders/frame_scene.hpp"
#include "gyrorig/renders/rig_scene.hpp"
#include "gyrorig/scene/scene.hpp"

namespace gyrorig::pipeline {

struct PendulumAt {
  double theta_rad = 0.0;
  double omega_rad_s = 0.0;
};

// The trace between its samples by cubic Hermite in theta with the trace's own rates as
// slopes: exact at the samples; at the 2 kHz internal rate its error (h^4 / 384 times
// theta'''') is far below 1e-9 rad. Clamped to the trace's ends.
PendulumAt pendulum_at(const sim::TruthTrace& trace, double t_s);

// Where a swing's frames start unless told: this long before the release, so the first frames
// show the pendulum held at its release angle (`gyrorig render`, a dataset's frames).
inline constexpr double kFramesBeforeRelease_s = 0.5;
double default_frames_start_s(const sim::TruthTrace& trace);

// Frame k at start_s + k / fps, at most `count` of them, none after the trace's end.
std::vector<double> swing_frame_times(const sim::TruthTrace& trace, double start_s, double fps,
                                      std::size_t count);

struct TrialFrame {
  double t_s = 0.0;
  PendulumAt truth;
  renders::FrameScene scene;
  renders::MarkerPositions markers;
};

// One frame per time, with the scene's camera. Throws what renders/ throws for a camera it
// cannot place.
std::vector<TrialFrame> frames_at(const scene::Scene& scene, const Physics& physics,
                                  const std::vector<double>& times_s);

}  // namespace gyrorig::pipeline
