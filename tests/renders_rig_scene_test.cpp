// The rig as drawn: every part of the real model in the frame scene at the pose Simbody gives
// it, a dead weight appearing with no renderer change, and the markers where the camera spec
// and the model put them. The drawn frame against the golden image:
// renders_gl_golden_frame_test.cpp.
#include "gyrorig/renders/rig_scene.hpp"

#include <Simbody.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "gyrorig/sim/simbody_access.hpp"

namespace gyrorig::renders {
namespace {

sim::RigSpec rig_with_dead_weight() {
  sim::RigSpec s;
  sim::PartSpec w;
  w.name = "end_weight";
  w.shape = sim::Shape::kBrick;
  w.size_x_m = 0.04, w.size_y_m = 0.02, w.size_z_m = 0.016;
  w.mass_kg = 0.1, w.distance_m = 0.49, w.offset_z_m = 0.011;
  s.dead_weights = {w};
  return s;
}

std::map<int, int> items_per_body(const FrameScene& scene) {
  std::map<int, int> n;
  for (const FrameItem& it : scene.items) ++n[it.body];
  return n;
}

TEST(RigScene, EveryBodyAndEveryGroundPartIsDrawn) {
  const sim::RigModel model(rig_with_dead_weight(), -40.0);
  const RigDrawing drawing(model, CameraSpec{});
  const FrameScene scene = drawing.scene_at(0.3);
  const auto n = items_per_body(scene);
  // Ground: base, two posts, axle, potentiometer, stopper pin and stand.
  EXPECT_EQ(n.at(0), 7);
  // The pendulum's parts: one body for the dynamics, one decoration per part.
  const auto& parts = sim::simbody_parts(model);
  EXPECT_EQ(n.at(static_cast<int>(sim::simbody_arm(model).getMobilizedBodyIndex())),
            static_cast<int>(parts.size()));
  EXPECT_EQ(parts.size(), 5u);  // arm, bob, end_weight, board, bracket
  EXPECT_EQ(n.at(-1), 4);       // renders' own: two chips on the board, two markers
  EXPECT_EQ(scene.items.size(), 7 + parts.size() + 4);
}

TEST(RigScene, EachPartSitsWhereSimbodyPutsItsBody) {
  const sim::RigSpec spec = rig_with_dead_weight();
  const sim::RigModel model(spec, -40.0);
  const RigDrawing drawing(model, CameraSpec{});
  const auto& matter = sim::simbody_matter(model);
  const auto& parts = sim::simbody_parts(model);
  const FrameScene at_rest = drawing.scene_at(0.0);
  for (double theta : {-0.7, 0.45}) {
    const SimTK::State s = sim::state_at(model, theta);
    const FrameScene scene = drawing.scene_at(theta);
    ASSERT_EQ(scene.items.size(), at_rest.items.size());
    std::size_t on_pendulum = 0;  // the pendulum's decorations come in the parts' order
    for (std::size_t i = 0; i < scene.items.size(); ++i) {
      const FrameItem& it = scene.items[i];
      if (it.body < 0) continue;
      const std::string name = it.body == 0 ? "ground" : parts.at(on_pendulum++).name;
      const SimTK::Transform X_GB =
          matter.getMobilizedBody(SimTK::MobilizedBodyIndex(it.body)).getBodyTransform(s);
      // Rigidly attached: the item's place in its body's frame is what it is at rest, where
      // every frame of the pendulum coincides with ground.
      const SimTK::Vec3 p_B = ~X_GB * SimTK::Vec3(it.X_GD.p[0], it.X_GD.p[1], it.X_GD.p[2]);
      const SimTK::Vec3 p_B0 = ~matter.getMobilizedBody(SimTK::MobilizedBodyIndex(it.body))
                                    .getBodyTransform(sim::state_at(model, 0.0)) *
                               SimTK::Vec3(at_rest.items[i].X_GD.p[0], at_rest.items[i].X_GD.p[1],
                                           at_rest.items[i].X_GD.p[2]);
      EXPECT_LT((p_B - p_B0).norm(), 1e-14);
      // And the closed form for the parts the spec places: R(theta) (0, -d, z).
      const sim::PartSpec* part = name == "bob"          ? &spec.bob
                                  : name == "end_weight" ? &spec.dead_weights[0]
                                                         : nullptr;
      double d = 0.0, z = 0.0;
      if (part != nullptr) {
        d = part->distance_m;
        z = part->offset_z_m;
      } else if (name == "arm") {
        d = (spec.arm.length_m - spec.arm.overhang_m) / 2;  // the bar's centre
      } else {
        continue;
      }
      EXPECT_NEAR(it.X_GD.p[0], d * std::sin(theta), 1e-12) << name;
      EXPECT_NEAR(it.X_GD.p[1], -d * std::cos(theta), 1e-12) << name;
      EXPECT_NEAR(it.X_GD.p[2], z, 1e-12) << name;
    }
    EXPECT_EQ(on_pendulum, parts.size());
  }
}

TEST(RigScene, ADeadWeightAppearsWithNoRendererChange) {
  const sim::RigModel plain(sim::RigSpec{}, -40.0);
  const sim::RigModel loaded(rig_with_dead_weight(), -40.0);
  const auto a = RigDrawing(plain, CameraSpec{}).scene_at(0.2);
  const auto b = RigDrawing(loaded, CameraSpec{}).scene_at(0.2);
  ASSERT_EQ(b.items.size(), a.items.size() + 1);
  int bricks_at_end = 0;
  for (const FrameItem& it : b.items) {
    const double r = std::hypot(it.X_GD.p[0], it.X_GD.p[1]);
    if (it.kind == ShapeKind::kBrick && std::abs(r - 0.49) < 1e-12) {
      ++bricks_at_end;
      EXPECT_NEAR(it.dims[0], 0.02, 1e-15);  // half of 40 mm
    }
  }
  EXPECT_EQ(bricks_at_end, 1);
}

TEST(RigScene, MarkersSitJustInFrontOfTheSurfaceUnderThem) {
  const sim::RigSpec spec;
  const sim::RigModel model(spec, -40.0);
  CameraSpec cam;
  const RigDrawing drawing(model, cam);
  // On the arm's front face, and at the axis on the front post's face (the frontmost part
  // there: the axle ends flush with it), each 0.5 mm proud.
  EXPECT_NEAR(drawing.markers().arm_B[2], spec.arm.thickness_m / 2 + 0.0005, 1e-15);
  EXPECT_NEAR(drawing.markers().pivot_B[2],
              spec.frame.post_gap_m / 2 + spec.frame.post_size_m + 0.0005, 1e-15);
  for (double theta : {-0.6, 0.1}) {
    const MarkerPositions m = drawing.markers_at(theta);
    const double d = cam.markers.arm_distance_m;
    EXPECT_NEAR(m.arm_G[0], d * std::sin(theta), 1e-15);
    EXPECT_NEAR(m.arm_G[1], -d * std::cos(theta), 1e-15);
    EXPECT_NEAR(m.pivot_G[0], 0.0, 1e-15);
    EXPECT_NEAR(m.pivot_G[1], 0.0, 1e-15);
    int discs = 0;
    for (const FrameItem& it : drawing.scene_at(theta).items) {
      if (it.kind != ShapeKind::kCircle || it.body != -1) continue;
      ++discs;
      EXPECT_TRUE(it.unlit);
      const Vec3& want = it.color_rgb == cam.markers.arm_color_rgb ? m.arm_G : m.pivot_G;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(it.X_GD.p[static_cast<std::size_t>(k)], want[static_cast<std::size_t>(k)],
                    1e-15);
      }
    }
    EXPECT_EQ(discs, 2);
  }

  cam.markers.arm_offset_z_m = 0.01;
  cam.markers.pivot_offset_z_m = 0.08;
  const RigDrawing given(model, cam);
  EXPECT_EQ(given.markers().arm_B[2], 0.01);
  EXPECT_EQ(given.markers().pivot_B[2], 0.08);

  cam = CameraSpec{};
  cam.markers.arm_distance_m = 0.8;  // beyond the 0.5 m arm
  EXPECT_THROW(RigDrawing(model, cam), std::invalid_argument);
  cam.markers.enabled = false;
  cam.markers.arm_offset_z_m = 0.0;
  EXPECT_EQ(items_per_body(RigDrawing(model, cam).scene_at(0.0)).at(-1), 2);  // chips only
}

TEST(RigScene, TheBoardsChipsSitOnItsComponentSide) {
  const sim::RigSpec spec;
  const sim::RigModel model(spec, -40.0);
  const RigDrawing drawing(model, CameraSpec{});
  const double theta = -0.3;
  const SimTK::State s = sim::state_at(model, theta);
  SimTK::Transform X_GI;
  for (const auto& part : sim::simbody_parts(model)) {
    if (part.name == "imu_board") X_GI = sim::part_pose(model, part, s);
  }
  int chips = 0;
  for (const FrameItem& it : drawing.scene_at(theta).items) {
    if (it.body != -1 || it.kind != ShapeKind::kBrick) continue;
    ++chips;
    const SimTK::Vec3 p_I = ~X_GI * SimTK::Vec3(it.X_GD.p[0], it.X_GD.p[1], it.X_GD.p[2]);
    EXPECT_NEAR(p_I[2], spec.imu.size_z_m / 2 + it.dims[2], 1e-12);   // resting on +z_I
    EXPECT_LT(std::abs(p_I[0]) + it.dims[0], spec.imu.size_x_m / 2);  // on the board
  }
  EXPECT_EQ(chips, 2);
}

}  // namespace
}  // namespace gyrorig::renders
