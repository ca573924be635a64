#pragma once
// The camera's intrinsics and extrinsics as a pinhole model, derived from the CameraSpec the
// renderer draws with, so a tracker can be handed exactly the camera that made the frames.
#include <array>

#include "gyrorig/renders/camera_spec.hpp"
#include "gyrorig/renders/frame_scene.hpp"

namespace gyrorig::renders {

// Image coordinates: pixel (i, j) (column i, row j from the top) has its centre at (i, j),
// so the image spans [-0.5, width - 0.5] x [-0.5, height - 0.5]. Camera frame C: x right,
// y down, z along the viewing direction (the usual computer-vision convention).
struct PinholeCamera {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0, fy_px = 0.0;  // focal lengths (equal: square pixels)
  double cx_px = 0.0, cy_px = 0.0;  // principal point: the image centre
  Pose X_GC;                        // camera pose in ground: columns of R are C's axes in G

  // Pixel coordinates of a ground point; throws std::domain_error if it is not in front.
  std::array<double, 2> project(const Vec3& p_G) const;
};

// Throws std::invalid_argument on a degenerate pose (eye at target, up along the view).
PinholeCamera pinhole_camera(const CameraSpec& camera);

}  // namespace gyrorig::renders
