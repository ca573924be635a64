// The optical tracker on images drawn here by exact perspective ray casting (no renderer): a
// grey scene with an arm bar, a magenta disc on the arm and a cyan one on the pivot axis,
// seen by an oblique camera. Each pixel is 8x8 sub-samples, so edge coverage is exact to 1/64.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "gyrorig/calib/optical_tracker.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {
namespace {

using core::kPi;

struct Disc {
  Eigen::Vector3d centre;  // in G, in a plane z = centre.z()
  double radius_m;
  Eigen::Vector3d color;
};

OpticalCamera oblique_camera(int w, int h) {
  // Looking from front right and a little above at the swing plane, 32 deg vertical view.
  const Eigen::Vector3d eye(0.55, -0.10, 1.45), target(0.0, -0.32, 0.0), up(0, 1, 0);
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(up).normalized();
  const Eigen::Vector3d y = z.cross(x);
  OpticalCamera c;
  c.fy_px = 0.5 * h / std::tan(16.0 * kPi / 180.0);
  c.fx_px = c.fy_px;
  c.cx_px = 0.5 * w - 0.5;
  c.cy_px = 0.5 * h - 0.5;
  c.R_GC.col(0) = x;
  c.R_GC.col(1) = y;
  c.R_GC.col(2) = z;
  c.p_GC = eye;
  return c;
}

// Ray-cast image: discs over an arm bar (grey, the plane z = 0) over a grey background.
std::vector<std::uint8_t> draw(const OpticalCamera& cam, int w, int h,
                               const std::vector<Disc>& discs, double theta) {
  std::vector<std::uint8_t> rgb(3 * static_cast<std::size_t>(w) * h);
  constexpr int kSub = 8;
  const Eigen::Vector3d n(0, 0, 1);
  const Eigen::Vector2d arm_dir(std::sin(theta), -std::cos(theta));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int j = 0; j < kSub; ++j) {
        for (int i = 0; i < kSub; ++i) {
          const Eigen::Vector2d px(x - 0.5 + (i + 0.5) / kSub, y - 0.5 + (j + 0.5) / kSub);
          Eigen::Vector3d c(0.90, 0.90, 0.92);  // background, slightly bluish grey
          const Eigen::Vector3d on_arm = back_project(cam, px, n, 0.0);
          const double along = on_arm.head<2>().dot(arm_dir);
          const double across = std::abs(on_arm.x() * arm_dir.y() - on_arm.y() * arm_dir.x());
          if (along > -0.03 && along < 0.5 && across < 0.0125) c = {0.72, 0.73, 0.75};
          for (const Disc& d : discs) {  // nearest last: discs are listed far to near
            const Eigen::Vector3d p = back_project(cam, px, n, d.centre.z());
            if ((p - d.centre).norm() <= d.radius_m) c = d.color;
          }
          sum += c;
        }
      }
      sum /= kSub * kSub;
      for (int k = 0; k < 3; ++k) {
        rgb[3 * (static_cast<std::size_t>(y) * w + x) + k] =
            static_cast<std::uint8_t>(std::lround(255.0 * sum[k]));
      }
    }
  }
  return rgb;
}

OpticalTrackerParams params_for(const OpticalCamera& cam) {
  OpticalTrackerParams p;
  p.camera = cam;
  p.arm = {Eigen::Vector3d(1, 0, 1), 0.0035, 0.012};
  p.pivot = {Eigen::Vector3d(0, 1, 1), 0.06, 0.012};
  return p;
}

TEST(OpticalTracker, ProjectAndBackProjectAreInverse) {
  const OpticalCamera cam = oblique_camera(640, 480);
  const Eigen::Vector3d p(0.123, -0.271, 0.0035);
  const Eigen::Vector2d px = project(cam, p);
  const Eigen::Vector3d q = back_project(cam, px, Eigen::Vector3d::UnitZ(), 0.0035);
  EXPECT_LT((q - p).norm(), 1e-12);
  // The target point projects onto the principal point.
  const Eigen::Vector2d c = project(cam, Eigen::Vector3d(0.0, -0.32, 0.0));
  EXPECT_NEAR(c.x(), 319.5, 1e-9);
  EXPECT_NEAR(c.y(), 239.5, 1e-9);
}

TEST(OpticalTracker, AngleAndCentroidsAcrossTheSwingFromAnObliqueCamera) {
  const int w = 320, h = 240;
  const OpticalCamera cam = oblique_camera(w, h);
  const OpticalTrackerParams params = params_for(cam);
  const double d = 0.20;
  for (double deg = -45.0; deg <= 45.0; deg += 7.5) {
    const double theta = deg * kPi / 180.0;
    const Disc arm{{d * std::sin(theta), -d * std::cos(theta), 0.0035}, 0.012, {1, 0, 1}};
    const Disc pivot{{0, 0, 0.06}, 0.012, {0, 1, 1}};
    const auto rgb = draw(cam, w, h, {arm, pivot}, theta);
    const OpticalFix fix = track_pendulum({w, h, rgb.data()}, params);
    ASSERT_TRUE(fix.found) << fix.problem;
    // The centroid of a projected disc is not the projection of its centre; for a disc of
    // radius r at depth Z the difference is of order f (r / Z)^2 ~ 0.01 px here, and 1/64
    // coverage steps add less: 0.05 px is well above both and far below the 0.5 px the
    // rendered frames must meet.
    EXPECT_LT((fix.arm.centroid_px - project(cam, arm.centre)).norm(), 0.05) << deg;
    EXPECT_LT((fix.pivot.centroid_px - project(cam, pivot.centre)).norm(), 0.05) << deg;
    // 0.05 px on each marker, at about 3.7 mm/px (320x240 here) over the 0.2 m lever, is
    // up to 0.053 deg each: 0.08 deg for the pair, independent errors.
    EXPECT_NEAR(fix.theta_rad * 180.0 / kPi, deg, 0.08);
    EXPECT_LT((fix.arm_G - arm.centre).norm(), 1e-3);
    // The whole disc's area is found: the first-order projected area is good to (r/Z)^2,
    // the 1/64 coverage steps to a fraction of a pixel of ~100: within 2 %.
    EXPECT_NEAR(fix.arm.coverage_sum / fix.arm.expected_area_px, 1.0, 0.02) << deg;
    EXPECT_NEAR(fix.pivot.coverage_sum / fix.pivot.expected_area_px, 1.0, 0.02) << deg;
  }
}

TEST(OpticalTracker, IgnoresOtherHuesAndSmallerBlobsOfTheSameHue) {
  const int w = 320, h = 240;
  const OpticalCamera cam = oblique_camera(w, h);
  const double theta = 0.3;
  const Disc arm{{0.2 * std::sin(theta), -0.2 * std::cos(theta), 0.0035}, 0.012, {1, 0, 1}};
  const Disc pivot{{0, 0, 0.06}, 0.012, {0, 1, 1}};
  const Disc red{{-0.15, -0.4, 0.0}, 0.03, {0.9, 0.1, 0.1}};  // another hue, larger
  const Disc speck{{0.15, -0.45, 0.0}, 0.004, {1, 0, 1}};     // same hue, smaller
  const auto rgb = draw(cam, w, h, {red, speck, arm, pivot}, theta);
  const OpticalFix fix = track_pendulum({w, h, rgb.data()}, params_for(cam));
  ASSERT_TRUE(fix.found);
  EXPECT_NEAR(fix.theta_rad, theta, 0.08 * kPi / 180.0);
}

TEST(OpticalTracker, RefusesAPartlyHiddenMarkerInsteadOfMismeasuringIt) {
  const int w = 320, h = 240;
  const OpticalCamera cam = oblique_camera(w, h);
  const double theta = 0.2;
  const Eigen::Vector3d c(0.2 * std::sin(theta), -0.2 * std::cos(theta), 0.0035);
  const Disc arm{c, 0.012, {1, 0, 1}};
  const Disc pivot{{0, 0, 0.06}, 0.012, {0, 1, 1}};
  // A grey disc in front covering a sliver of the arm marker's edge.
  const Disc cover{c + Eigen::Vector3d(0.02, 0.0, 0.01), 0.012, {0.3, 0.3, 0.3}};
  const auto rgb = draw(cam, w, h, {arm, pivot, cover}, theta);
  OpticalTrackerParams p = params_for(cam);
  const OpticalFix fix = track_pendulum({w, h, rgb.data()}, p);
  EXPECT_FALSE(fix.found);
  EXPECT_NE(fix.problem.find("the arm marker covers"), std::string::npos) << fix.problem;
  EXPECT_NE(fix.problem.find("partly hidden"), std::string::npos) << fix.problem;
  // Without the radius the area is not checked, and the hidden sliver biases the angle.
  p.arm.radius_m = 0.0;
  const OpticalFix blind = track_pendulum({w, h, rgb.data()}, p);
  ASSERT_TRUE(blind.found);
  EXPECT_GT(std::abs(blind.theta_rad - theta), 0.1 * kPi / 180.0);
}

TEST(OpticalTracker, ProjectedDiscAreaIsTheSolidAngleInPixels) {
  // Head-on at distance Z on the optical axis: a circle of radius f r / Z.
  OpticalCamera cam;
  cam.fx_px = cam.fy_px = 500.0;
  cam.p_GC = {0, 0, 2.0};
  cam.R_GC << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // looking down -z, image y down = -y
  const double r = 0.01;
  EXPECT_NEAR(projected_disc_area_px(cam, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), r),
              kPi * std::pow(500.0 * r / 2.0, 2), 1e-9);
  // Tilted by 60 deg about x: foreshortened by cos 60.
  const Eigen::Vector3d n(0, std::sin(kPi / 3), std::cos(kPi / 3));
  EXPECT_NEAR(projected_disc_area_px(cam, Eigen::Vector3d::Zero(), n, r),
              0.5 * kPi * std::pow(500.0 * r / 2.0, 2), 1e-9);
}

TEST(OpticalTracker, SaysWhichMarkerIsMissing) {
  const int w = 160, h = 120;
  const OpticalCamera cam = oblique_camera(w, h);
  const Disc pivot{{0, 0, 0.06}, 0.012, {0, 1, 1}};
  const auto rgb = draw(cam, w, h, {pivot}, 0.0);
  const OpticalFix fix = track_pendulum({w, h, rgb.data()}, params_for(cam));
  EXPECT_FALSE(fix.found);
  EXPECT_EQ(fix.problem, "the arm marker is not in view");
  EXPECT_TRUE(fix.pivot.found);
}

TEST(OpticalTracker, RejectsBadInput) {
  const OpticalCamera cam = oblique_camera(160, 120);
  OpticalTrackerParams p = params_for(cam);
  EXPECT_THROW(track_pendulum({0, 0, nullptr}, p), std::invalid_argument);
  std::vector<std::uint8_t> rgb(3 * 160 * 120, 128);
  p.arm.color_rgb = {0.5, 0.5, 0.5};  // grey: no hue to segment by
  EXPECT_THROW(track_pendulum({160, 120, rgb.data()}, p), std::invalid_argument);
  p = params_for(cam);
  p.zero_direction = {0, 0, 2};  // along the normal
  EXPECT_THROW(track_pendulum({160, 120, rgb.data()}, p), std::invalid_argument);
  // A ray in the plane z = 1.45 of the eye never reaches another plane of constant z.
  OpticalCamera side = cam;
  side.R_GC = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_THROW(back_project(side, {side.cx_px, side.cy_px}, Eigen::Vector3d::UnitZ(), 0.0),
               std::domain_error);
}

}  // namespace
}  // namespace gyrorig::calib
