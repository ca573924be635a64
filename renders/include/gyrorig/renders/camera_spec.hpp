#pragma once
// The virtual camera as plain parameters: what scenes/ reads from the `camera:` section and
// renders/ draws with. Ground frame G as in sim/rig_spec.hpp (+y up, pivot axis along +z
// towards the camera, origin on the pivot axis). Public headers stay C++17 and Simbody-free.
#include <array>
#include <optional>

namespace gyrorig::renders {

// One directional light plus an ambient term (fractions of each surface's own colour).
struct LightSpec {
  std::array<double, 3> direction{-0.45, -0.65, -0.75};  // the way the light travels, in G
  std::array<double, 3> color_rgb{1.0, 1.0, 1.0};
  double ambient = 0.35;   // share of the surface colour lit without the light
  double specular = 0.15;  // strength of the white highlight
};

// Fiducial markers: flat unlit discs facing +z (along the pivot axis, towards the camera), the
// optical tracker's targets. They are the camera's, not the model's: renders adds them to the
// frame scene from the arm's pose, so the physics carries no optical parts.
struct MarkerSpec {
  bool enabled = true;
  double radius_m = 0.009;
  // On the arm, `arm_distance_m` from the pivot axis along the arm, in the plane z =
  // arm_offset_z_m of the arm frame B. Unset: just in front of the arm's front face.
  double arm_distance_m = 0.38;
  std::optional<double> arm_offset_z_m;
  std::array<double, 3> arm_color_rgb{1.0, 0.0, 1.0};  // magenta: no rig part has that hue
  // On the pivot axis, in the plane z = pivot_offset_z_m. Unset: just in front of the
  // nearest part of the rig drawn on the axis (so the camera sees it).
  std::optional<double> pivot_offset_z_m;
  std::array<double, 3> pivot_color_rgb{0.0, 1.0, 1.0};  // cyan
};

struct CameraSpec {
  // Pose in G (metres): where the camera is, what it looks at, and which way is up. The
  // default looks from the front right, 37 deg off the pivot axis and from above, so the
  // arm is seen past the front post at every angle and the IMU board shows its face.
  std::array<double, 3> eye_m{0.75, 0.22, 1.00};
  std::array<double, 3> target_m{0.0, -0.30, 0.0};
  std::array<double, 3> up{0.0, 1.0, 0.0};
  double fov_y_deg = 34.0;  // vertical field of view; square pixels
  int width_px = 640;
  int height_px = 480;
  // Supersampling per axis (1 = none): the frame is drawn at supersample times the size and
  // box-filtered down, which is deterministic, unlike driver multisampling choices.
  int supersample = 2;
  std::array<double, 3> background_rgb{0.93, 0.94, 0.96};
  LightSpec light;
  bool overlay = true;  // time and angle in the top-left corner
  MarkerSpec markers;
};

}  // namespace gyrorig::renders
