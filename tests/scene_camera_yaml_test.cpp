// The camera: reader (scenes/src/camera_yaml.cpp).
#include <gtest/gtest.h>

#include <string>

#include "gyrorig/scene/scene.hpp"
#include "sections.hpp"
#include "support/scene_error_of.hpp"

namespace gyrorig::scene {
namespace {

renders::CameraSpec read_text(const std::string& text) {
  YamlReader root(YAML::Load(text), "t.yaml", "");
  YamlReader cam = root.child("camera");
  const renders::CameraSpec c = read_camera(cam);
  root.finish();
  return c;
}

std::string error_of(const std::string& text) {
  return testing::scene_error_of([&] { read_text(text); });
}

TEST(CameraYaml, EmptySectionGivesTheStructDefaults) {
  const renders::CameraSpec c = read_text("camera: {}\n");
  const renders::CameraSpec d;
  EXPECT_EQ(c.eye_m, d.eye_m);
  EXPECT_EQ(c.target_m, d.target_m);
  EXPECT_EQ(c.fov_y_deg, d.fov_y_deg);
  EXPECT_EQ(c.width_px, d.width_px);
  EXPECT_EQ(c.supersample, d.supersample);
  EXPECT_EQ(c.light.direction, d.light.direction);
  EXPECT_EQ(c.markers.arm_color_rgb, d.markers.arm_color_rgb);
  EXPECT_FALSE(c.markers.arm_offset_z_m.has_value());
  EXPECT_FALSE(c.markers.pivot_offset_z_m.has_value());
}

TEST(CameraYaml, ReadsEveryKey) {
  const renders::CameraSpec c = read_text(R"(camera:
  eye_m: [1, 2, 3]
  target_m: [0, 0.5, 0]
  up: [0, 0, 1]
  fov_y_deg: 50
  width_px: 320
  height_px: 200
  supersample: 3
  background_rgb: [0, 0.5, 1]
  overlay: false
  light: {direction: [0, -1, 0], color_rgb: [1, 0.9, 0.8], ambient: 0.2, specular: 0}
  markers:
    enabled: false
    radius_m: 0.01
    arm_distance_m: 0.3
    arm_offset_z_m: 0.004
    arm_color_rgb: [1, 1, 0]
    pivot_offset_z_m: 0.08
    pivot_color_rgb: [0, 0, 1]
)");
  EXPECT_EQ(c.eye_m, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(c.up, (std::array<double, 3>{0, 0, 1}));
  EXPECT_EQ(c.fov_y_deg, 50);
  EXPECT_EQ(c.width_px, 320);
  EXPECT_EQ(c.height_px, 200);
  EXPECT_EQ(c.supersample, 3);
  EXPECT_FALSE(c.overlay);
  EXPECT_EQ(c.light.color_rgb[2], 0.8);
  EXPECT_EQ(c.light.ambient, 0.2);
  EXPECT_FALSE(c.markers.enabled);
  EXPECT_EQ(c.markers.radius_m, 0.01);
  EXPECT_EQ(c.markers.arm_distance_m, 0.3);
  EXPECT_EQ(*c.markers.arm_offset_z_m, 0.004);
  EXPECT_EQ(*c.markers.pivot_offset_z_m, 0.08);
  EXPECT_EQ(c.markers.pivot_color_rgb, (std::array<double, 3>{0, 0, 1}));
}

TEST(CameraYaml, RejectsWhatCannotBeDrawnOrTracked) {
  EXPECT_EQ(error_of("camera:\n  eye_m: [0, 0, 1]\n  target_m: [0, 0, 1]\n"),
            "t.yaml:3: camera.target_m: must be at least 1 mm from eye_m");
  EXPECT_NE(error_of("camera:\n  eye_m: [0, 1, 0]\n  target_m: [0, 0, 0]\n").find("camera.up"),
            std::string::npos);
  EXPECT_NE(error_of("camera:\n  fov_y_deg: 0\n").find("camera.fov_y_deg: value 0 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of("camera:\n  width_px: 8192\n  supersample: 3\n").find("16384"),
            std::string::npos);
  EXPECT_NE(error_of("camera:\n  width_px: 64.5\n").find("camera.width_px"), std::string::npos);
  EXPECT_NE(error_of("camera:\n  light: {direction: [0, 0, 0]}\n").find("camera.light.direction"),
            std::string::npos);
  EXPECT_NE(error_of("camera:\n  light: {ambient: 1.5}\n").find("camera.light.ambient"),
            std::string::npos);
  EXPECT_NE(error_of("camera:\n  markers: {arm_color_rgb: [0.5, 0.5, 0.55]}\n")
                .find("camera.markers.arm_color_rgb: needs a strong hue"),
            std::string::npos);
  EXPECT_NE(error_of("camera:\n  markers: {pivot_color_rgb: [0.9, 0.1, 0.8]}\n")
                .find("camera.markers.pivot_color_rgb: must differ in hue"),
            std::string::npos);
  EXPECT_NE(error_of("camera:\n  markers: {radius_m: 0}\n").find("camera.markers.radius_m"),
            std::string::npos);
  EXPECT_NE(error_of("camera:\n  fov_deg: 30\n").find("camera.fov_deg: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("camera:\n  light: {colour_rgb: [1, 1, 1]}\n").find("camera.light.colour_rgb"),
            std::string::npos);
}

TEST(CameraYaml, TheSceneFilesCarryACameraTheRendererAccepts) {
  for (const char* name : {"paper_idg300", "paper_idg500", "paper_idg300_xr", "paper_idg500_xr",
                           "paper_dead_weights"}) {
    const Scene s = load_scene(std::string(GYRORIG_SCENES_DIR) + "/" + name + ".yaml");
    EXPECT_EQ(s.camera.width_px, 640) << name;
    EXPECT_EQ(s.camera.height_px, 480) << name;
    EXPECT_NE(s.resolved_yaml.find("fov_y_deg"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace gyrorig::scene
