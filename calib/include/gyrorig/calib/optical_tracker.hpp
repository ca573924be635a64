#pragma once
// The optical angle reference: finds two coloured fiducial markers in a camera image (one on
// the arm, one on the pivot axis), back-projects their centroids onto the swing plane through
// a calibrated pinhole camera, and returns the arm's angle in that plane. It sees only the
// image and the camera's parameters, as a lab's tracker would: no model, no truth.
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace gyrorig::calib {

// 8-bit RGB, row-major, top row first; pixel (x, y) at rgb[3 * (y * width_px + x)].
struct OpticalImage {
  int width_px = 0;
  int height_px = 0;
  const std::uint8_t* rgb = nullptr;
};

// Pinhole intrinsics and extrinsics. Pixel (i, j) has its centre at image coordinates (i, j).
// Camera frame C: x right, y down, z along the view. R_GC's columns are C's axes in the
// reference frame G; p_GC is the centre of projection in G.
struct OpticalCamera {
  double fx_px = 0.0, fy_px = 0.0;
  double cx_px = 0.0, cy_px = 0.0;
  Eigen::Matrix3d R_GC = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_GC = Eigen::Vector3d::Zero();
};

// A flat marker of one colour whose centre lies in the plane {p : n . p = plane_offset_m},
// n the unit vector along OpticalTrackerParams::plane_normal.
// A marker whose radius is known (radius_m > 0) is also checked for occlusion: the area found
// must be what a whole disc of that radius covers at the back-projected place.
struct OpticalMarker {
  Eigen::Vector3d color_rgb{1.0, 0.0, 1.0};  // in [0, 1]
  double plane_offset_m = 0.0;
  double radius_m = 0.0;  // 0: area not checked
};

struct OpticalTrackerParams {
  OpticalCamera camera;
  Eigen::Vector3d plane_normal{0.0, 0.0, 1.0};     // the pivot axis in G
  Eigen::Vector3d zero_direction{0.0, -1.0, 0.0};  // arm direction at angle 0 (hanging)
  OpticalMarker arm;
  OpticalMarker pivot{Eigen::Vector3d(0.0, 1.0, 1.0), 0.0};
  // Segmentation by hue: a pixel's chroma (colour minus its grey level) is split into a part
  // along the marker's chroma, `coverage` (1 on the marker, 0 on grey, the area fraction on
  // an anti-aliased edge over grey) and a residual across it, in units of the marker's own
  // chroma. Core pixels have coverage >= min_core_coverage and residual <= max_core_residual.
  double min_core_coverage = 0.5;
  double max_core_residual = 0.3;
  int min_core_pixels = 4;  // a blob smaller than this is noise, not a marker
  int edge_px = 2;          // the blob grown by this much supplies the edge pixels' weights
  // Area found over the area a whole disc projects to. A part hidden behind something pulls
  // the centroid towards the visible side, so such a marker is refused rather than used.
  double min_area_fraction = 0.95;
  double max_area_fraction = 1.05;
};

struct MarkerBlob {
  bool found = false;
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();  // coverage-weighted
  int core_pixels = 0;
  double coverage_sum = 0.0;      // the marker's area in pixels, edges counted by their fraction
  double expected_area_px = 0.0;  // what the whole disc would cover (0: radius not given)
};

struct OpticalFix {
  bool found = false;
  std::string problem;     // why not, when not found
  double theta_rad = 0.0;  // counter-clockwise seen from +plane_normal, 0 along zero_direction
  MarkerBlob arm, pivot;
  Eigen::Vector3d arm_G = Eigen::Vector3d::Zero();  // back-projected centres in G
  Eigen::Vector3d pivot_G = Eigen::Vector3d::Zero();
};

// The largest connected blob of the colour and its sub-pixel centroid.
MarkerBlob find_marker(const OpticalImage& image, const Eigen::Vector3d& color_rgb,
                       const OpticalTrackerParams& params);

// Where the viewing ray through image point `px` meets the plane {p : n . p = offset}.
// Throws std::domain_error when the ray is parallel to the plane or meets it behind the camera.
Eigen::Vector3d back_project(const OpticalCamera& camera, const Eigen::Vector2d& px,
                             const Eigen::Vector3d& plane_normal, double plane_offset_m);

// Pixel coordinates of a point in G (the forward model of back_project).
Eigen::Vector2d project(const OpticalCamera& camera, const Eigen::Vector3d& p_G);

// Image area in pixels of a small disc of radius r centred at p_G with unit normal n: its
// solid angle times the pixels per steradian there, pi r^2 fx fy |n . (C - p)| / Z^3
// (Z the depth along the optical axis), exact to first order in r / Z.
double projected_disc_area_px(const OpticalCamera& camera, const Eigen::Vector3d& p_G,
                              const Eigen::Vector3d& normal, double radius_m);

// Both markers, back-projected, and the angle of pivot->arm in the swing plane. Throws
// std::invalid_argument on an empty image or a degenerate plane; a frame without a marker,
// or with one partly hidden, is not an error: found is false and problem says which.
OpticalFix track_pendulum(const OpticalImage& image, const OpticalTrackerParams& params);

}  // namespace gyrorig::calib
