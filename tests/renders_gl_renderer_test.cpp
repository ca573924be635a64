// The GL drawing of plain frame scenes against closed forms: where a shape lands (the
// pinhole projection), how big it is, how bright a lit face is (Lambert), occlusion,
// translucency, and byte-identical frames across renderers and threads.
#include "gyrorig/renders_gl/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "gyrorig/core/units.hpp"
#include "gyrorig/renders/pinhole.hpp"

namespace gyrorig::renders {
namespace {

CameraSpec front_camera() {
  CameraSpec c;
  c.eye_m = {0.0, 0.0, 1.0};
  c.target_m = {0.0, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.fov_y_deg = 30.0;
  c.width_px = 160;
  c.height_px = 120;
  c.supersample = 4;
  c.background_rgb = {0.0, 0.0, 0.0};
  c.light.direction = {0.0, 0.0, -1.0};
  c.light.specular = 0.0;
  return c;
}

FrameItem sphere(const Vec3& p, double r, const Vec3& rgb, bool unlit) {
  FrameItem it;
  it.kind = ShapeKind::kEllipsoid;
  it.X_GD.p = p;
  it.dims = {r, r, r};
  it.color_rgb = rgb;
  it.unlit = unlit;
  return it;
}

FrameItem brick(const Vec3& p, const Vec3& half, const Vec3& rgb) {
  FrameItem it;
  it.kind = ShapeKind::kBrick;
  it.X_GD.p = p;
  it.dims = half;
  it.color_rgb = rgb;
  return it;
}

TEST(Renderer, EmptySceneIsTheBackground) {
  CameraSpec cam = front_camera();
  cam.background_rgb = {0.2, 0.4, 0.6};
  Renderer r(cam);
  const RgbImage img = r.render({});
  ASSERT_EQ(img.width, 160);
  ASSERT_EQ(img.height, 120);
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    ASSERT_EQ(img.rgb[i], 51);
    ASSERT_EQ(img.rgb[i + 1], 102);
    ASSERT_EQ(img.rgb[i + 2], 153);
  }
}

TEST(Renderer, ASphereLandsOnItsPinholeProjectionWithItsApparentSize) {
  CameraSpec cam = front_camera();
  cam.eye_m = {0.3, 0.2, 1.2};  // off-axis, so the sphere is seen obliquely
  const PinholeCamera pin = pinhole_camera(cam);
  Renderer r(cam);
  const Vec3 centre{0.05, -0.04, 0.02};
  const double radius = 0.03;
  const RgbImage img = r.render({{sphere(centre, radius, {1, 1, 1}, true)}});
  double sw = 0, sx = 0, sy = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const double w = img.at(x, y)[0] / 255.0;  // coverage: white on black
      sw += w;
      sx += w * x;
      sy += w * y;
    }
  }
  const auto p = pin.project(centre);
  // A sphere's outline is an ellipse whose centre is off the projected centre by about
  // f (r/Z)^2 tan(angle) ~ 0.01 px here; the facets (48 x 24) and 1/16 coverage steps add
  // a few hundredths: 0.05 px.
  EXPECT_NEAR(sx / sw, p[0], 0.05);
  EXPECT_NEAR(sy / sw, p[1], 0.05);
  // Area: the silhouette seen from distance D subtends a cone of half-angle asin(r / D);
  // in the image it is close to a circle of radius f tan(asin(r / D)). Within 1 %
  // (the 48-gon's area is 0.3 % short, the off-axis ellipse is 0.2 % longer).
  const double D =
      std::sqrt(std::pow(centre[0] - cam.eye_m[0], 2) + std::pow(centre[1] - cam.eye_m[1], 2) +
                std::pow(centre[2] - cam.eye_m[2], 2));
  const double rho = pin.fy_px * std::tan(std::asin(radius / D));
  EXPECT_NEAR(sw, core::kPi * rho * rho, 0.01 * core::kPi * rho * rho);
}

TEST(Renderer, LitFacesFollowLambertsLaw) {
  CameraSpec cam = front_camera();
  cam.light.ambient = 0.3;
  const Vec3 colour{0.8, 0.6, 0.4};
  // Four shapes whose surface at the image centre faces the camera (+z): a brick's face, a
  // cylinder's cap (turned so its +y axis is +z), a disc and a sphere.
  FrameItem cap;
  cap.kind = ShapeKind::kCylinder;
  cap.X_GD.R = {1, 0, 0, 0, 0, -1, 0, 1, 0};  // D's y along G's z
  cap.dims = {0.3, 0.05, 0};
  FrameItem disc;
  disc.kind = ShapeKind::kCircle;
  disc.dims = {0.3, 0, 0};
  FrameItem ball = sphere({0, 0, -0.3}, 0.3, colour, false);
  for (FrameItem* it : {&cap, &disc}) it->color_rgb = colour;
  const FrameItem shapes[] = {brick({0, 0, 0}, {0.5, 0.5, 0.05}, colour), cap, disc, ball};
  for (double angle_deg : {0.0, 60.0}) {
    const double a = angle_deg * core::kPi / 180.0;
    cam.light.direction = {std::sin(a), 0.0, -std::cos(a)};  // travels onto the +z face
    Renderer r(cam);
    for (const FrameItem& shape : shapes) {
      const RgbImage img = r.render({{shape}});
      const std::uint8_t* px = img.at(80, 60);
      for (int k = 0; k < 3; ++k) {
        const double want = 255.0 * colour[static_cast<std::size_t>(k)] *
                            (cam.light.ambient + (1.0 - cam.light.ambient) * std::cos(a));
        // 8-bit rounding and GL's single-precision lighting: within 1 level. The sphere's
        // normals are interpolated across 7.5 deg facets: cos(3.75 deg) = 0.998, 1 level more.
        const double tol = shape.kind == ShapeKind::kEllipsoid ? 2.0 : 1.0;
        EXPECT_NEAR(px[k], want, tol)
            << angle_deg << " deg, kind " << static_cast<int>(shape.kind) << ", channel " << k;
      }
    }
  }
}

TEST(Renderer, NearerShapesHideFartherOnesWhateverTheOrder) {
  Renderer r(front_camera());
  const FrameItem near_red = sphere({0, 0, 0.2}, 0.05, {1, 0, 0}, true);
  const FrameItem far_blue = brick({0, 0, -0.2}, {0.3, 0.3, 0.01}, {0, 0, 1});
  FrameItem blue_unlit = far_blue;
  blue_unlit.unlit = true;
  for (const FrameScene& s :
       {FrameScene{{near_red, blue_unlit}}, FrameScene{{blue_unlit, near_red}}}) {
    const RgbImage img = r.render(s);
    EXPECT_EQ(img.at(80, 60)[0], 255);
    EXPECT_EQ(img.at(80, 60)[2], 0);
    EXPECT_EQ(img.at(80, 20)[2], 255);  // outside the sphere, on the brick
  }
}

TEST(Renderer, TranslucentShapesBlendOverWhatIsBehind) {
  Renderer r(front_camera());
  FrameItem glass = brick({0, 0, 0.1}, {0.05, 0.05, 0.01}, {1, 1, 1});
  glass.unlit = true;
  glass.opacity = 0.25;
  FrameItem wall = brick({0, 0, -0.1}, {0.3, 0.3, 0.01}, {0, 0, 1});
  wall.unlit = true;
  const RgbImage img = r.render({{glass, wall}});  // drawn after the opaque wall
  const std::uint8_t* px = img.at(80, 60);
  EXPECT_NEAR(px[0], 0.25 * 255, 1.0);
  EXPECT_NEAR(px[2], 255, 1.0);
}

TEST(Renderer, EveryShapeKindDraws) {
  Renderer r(front_camera());
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0, 0.05, 0}};
  mesh->triangles = {{0, 1, 2}};
  for (ShapeKind k : {ShapeKind::kBrick, ShapeKind::kCylinder, ShapeKind::kEllipsoid,
                      ShapeKind::kCircle, ShapeKind::kCone, ShapeKind::kTorus, ShapeKind::kLine,
                      ShapeKind::kPoint, ShapeKind::kFrame, ShapeKind::kArrow, ShapeKind::kMesh}) {
    FrameItem it;
    it.kind = k;
    it.dims = {0.05, 0.04, 0.03};
    it.p1 = {-0.05, -0.03, 0.0};
    it.p2 = {0.06, 0.04, 0.0};
    it.mesh = mesh;
    it.color_rgb = {1, 1, 1};
    it.color_given = true;
    it.line_width_px = 2.0;
    if (k == ShapeKind::kPoint) it.p1 = {0, 0, 0};
    const RgbImage img = r.render({{it}});
    int lit = 0;
    for (std::size_t i = 0; i < img.rgb.size(); ++i) lit += img.rgb[i] > 40;
    EXPECT_GT(lit, 6) << static_cast<int>(k);
  }
}

TEST(Renderer, FramesAreByteIdenticalAcrossRenderersAndThreads) {
  CameraSpec cam = front_camera();
  cam.supersample = 2;
  cam.light.direction = {-0.4, -0.6, -0.7};
  cam.light.specular = 0.3;
  const FrameScene scene{{sphere({0.02, 0.01, 0}, 0.06, {0.7, 0.3, 0.2}, false),
                          brick({-0.05, -0.05, -0.05}, {0.04, 0.08, 0.02}, {0.2, 0.5, 0.7})}};
  Renderer first(cam);
  const RgbImage a = first.render(scene);
  EXPECT_EQ(first.render(scene).rgb, a.rgb);
  RgbImage b, c;
  std::thread t1([&] {
    Renderer r(cam);
    b = r.render(scene);
  });
  std::thread t2([&] {
    Renderer r(cam);
    c = r.render(scene);
  });
  t1.join();
  t2.join();
  EXPECT_EQ(b.rgb, a.rgb);
  EXPECT_EQ(c.rgb, a.rgb);
}

}  // namespace
}  // namespace gyrorig::renders
