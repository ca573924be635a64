#pragma once
// The rig as the camera sees it: every decoration of the Simbody model at a pin angle, plus
// what belongs to the camera rather than to the physics (the fiducial markers) and the IMU
// board's chips, which the model does not carry (see renders/README.md).
#include "gyrorig/renders/camera_spec.hpp"
#include "gyrorig/renders/frame_scene.hpp"
#include "gyrorig/sim/rig_model.hpp"

namespace gyrorig::renders {

// Marker centres in the arm frame B (origin on the pivot axis, -y along the arm), with the
// scene's defaults resolved: unset offsets put each disc 0.5 mm in front of the frontmost
// surface under it, so it is never buried in a part.
struct MarkerPlacement {
  Vec3 arm_B{0, 0, 0};
  Vec3 pivot_B{0, 0, 0};
  double radius_m = 0.0;
};

struct MarkerPositions {
  Vec3 arm_G{0, 0, 0};
  Vec3 pivot_G{0, 0, 0};
};

class RigDrawing {
 public:
  // Resolves the marker placement once (a walk at theta = 0). The model must outlive this.
  RigDrawing(const sim::RigModel& model, const CameraSpec& camera);

  // Thread-safe: each call makes its own Simbody state.
  FrameScene scene_at(double theta_rad) const;
  // The markers' true centres in ground, from the arm's pose in the model.
  MarkerPositions markers_at(double theta_rad) const;
  const MarkerPlacement& markers() const { return placement_; }
  const CameraSpec& camera() const { return camera_; }

 private:
  const sim::RigModel& model_;
  CameraSpec camera_;
  MarkerPlacement placement_;
};

}  // namespace gyrorig::renders
