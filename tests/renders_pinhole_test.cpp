#include "gyrorig/renders/pinhole.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include "gyrorig/core/units.hpp"

namespace gyrorig::renders {
namespace {

CameraSpec looking_down_z(double distance_m) {
  CameraSpec c;
  c.eye_m = {0.0, 0.0, distance_m};
  c.target_m = {0.0, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.fov_y_deg = 40.0;
  c.width_px = 640;
  c.height_px = 480;
  return c;
}

TEST(Pinhole, IntrinsicsFollowFromFieldOfViewAndSize) {
  const PinholeCamera cam = pinhole_camera(looking_down_z(2.0));
  EXPECT_NEAR(cam.fy_px, 240.0 / std::tan(20.0 * core::kPi / 180.0), 1e-9);
  EXPECT_EQ(cam.fx_px, cam.fy_px);
  EXPECT_EQ(cam.cx_px, 319.5);
  EXPECT_EQ(cam.cy_px, 239.5);
}

TEST(Pinhole, ProjectsWithXRightAndYDown) {
  const PinholeCamera cam = pinhole_camera(looking_down_z(2.0));
  const auto c = cam.project({0.0, 0.0, 0.0});
  EXPECT_NEAR(c[0], 319.5, 1e-12);
  EXPECT_NEAR(c[1], 239.5, 1e-12);
  // 0.1 m right of the axis at 2 m: fx * 0.05 pixels right; up in the world is up in the image.
  const auto r = cam.project({0.1, 0.2, 0.0});
  EXPECT_NEAR(r[0], 319.5 + cam.fx_px * 0.05, 1e-9);
  EXPECT_NEAR(r[1], 239.5 - cam.fy_px * 0.10, 1e-9);
  // A point on the upper edge of the field of view lands on the image's top edge (-0.5).
  const double y_top = 2.0 * std::tan(20.0 * core::kPi / 180.0);
  EXPECT_NEAR(cam.project({0.0, y_top, 0.0})[1], -0.5, 1e-9);
  EXPECT_THROW(cam.project({0.0, 0.0, 3.0}), std::domain_error);  // behind the eye
}

TEST(Pinhole, ExtrinsicsAreARotationAboutTheEye) {
  CameraSpec spec = looking_down_z(1.0);
  spec.eye_m = {0.75, 0.22, 1.0};
  spec.target_m = {0.0, -0.3, 0.0};
  const PinholeCamera cam = pinhole_camera(spec);
  const auto& R = cam.X_GC.R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double dot = 0.0;
      for (int k = 0; k < 3; ++k) dot += R[3 * k + i] * R[3 * k + j];
      EXPECT_NEAR(dot, i == j ? 1.0 : 0.0, 1e-12);
    }
  }
  // Right-handed, and the target is on the optical axis.
  const double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
                     R[2] * (R[3] * R[7] - R[4] * R[6]);
  EXPECT_NEAR(det, 1.0, 1e-12);
  const auto c = cam.project(spec.target_m);
  EXPECT_NEAR(c[0], cam.cx_px, 1e-9);
  EXPECT_NEAR(c[1], cam.cy_px, 1e-9);
}

TEST(Pinhole, RejectsDegeneratePoses) {
  CameraSpec spec = looking_down_z(1.0);
  spec.target_m = spec.eye_m;
  EXPECT_THROW(pinhole_camera(spec), std::invalid_argument);
  spec = looking_down_z(1.0);
  spec.up = {0.0, 0.0, 1.0};
  EXPECT_THROW(pinhole_camera(spec), std::invalid_argument);
}

}  // namespace
}  // namespace gyrorig::renders
