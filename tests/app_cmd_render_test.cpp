// gyrorig render as a user runs it: the files, and bad input rejected with exit status 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "support/run_gyrorig.hpp"

namespace gyrorig {
namespace {

TEST(RenderCommand, RendersAShortTrialAndRejectsBadInput) {
  testing::TempDir dir("render_cmd");
  const std::string quick =
      " --set trial.max_duration_s=1 --set trial.rest_s=0.2 --width 96 --height 72 --duration 0.2";
  const auto r = testing::run_gyrorig("render --out " + dir.str() + quick);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("rendered 6 frames"), std::string::npos) << r.out;
  for (const char* f : {"frames/frame_00005.png", "frames.csv", "frames_truth.csv", "camera.json",
                        "contact_sheet.png", "animation.gif", "scene.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  }
  EXPECT_EQ(testing::run_gyrorig("render --out " + dir.str() + quick + " --fps -3").status, 2);
  const auto bad = testing::run_gyrorig("render --out " + dir.str() + quick +
                                        " --set camera.markers.arm_color_rgb=[0.5,0.5,0.5]");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("camera.markers.arm_color_rgb"), std::string::npos) << bad.err;
}

TEST(RenderCommand, WithoutOsmesaRenderSaysSoAndTheRestRuns) {
  testing::TempDir dir("render_nogl");
  // The child inherits this: gyrorig loads OSMesa at run time from the named file.
  ::setenv("GYRORIG_OSMESA_LIBRARY", "/nonexistent/libOSMesa.so.8", 1);
  const auto r =
      testing::run_gyrorig("render --out " + dir.str() + "/r --set trial.max_duration_s=1");
  const auto s =
      testing::run_gyrorig("simulate --out " + dir.str() + "/s --set trial.max_duration_s=1");
  ::unsetenv("GYRORIG_OSMESA_LIBRARY");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot render: no OpenGL context: cannot load OSMesa"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "r"));  // nothing written
  EXPECT_EQ(s.status, 0) << s.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "s" / "truth.csv"));
}

}  // namespace
}  // namespace gyrorig
