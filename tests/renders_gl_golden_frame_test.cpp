// The paper scene's frame, drawn by the Renderer, against the golden image in tests/data
// (renders/README.md says when and how to regenerate it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "gyrorig/core/units.hpp"
#include "gyrorig/renders/rig_scene.hpp"
#include "gyrorig/renders_gl/png.hpp"
#include "gyrorig/renders_gl/renderer.hpp"
#include "gyrorig/scene/scene.hpp"
#include "support/image_difference.hpp"

namespace gyrorig::renders {
namespace {

// The tolerance: tests/support/image_difference.hpp.
using test::image_difference;
using test::same_frame;

TEST(RigScene, GoldenFrameOfThePaperRig) {
  const scene::Scene sc = scene::load_scene(scene::default_scene_path());
  const sim::RigModel model(sc.rig, sc.trial.release_deg);
  const RigDrawing drawing(model, sc.camera);
  Renderer renderer(sc.camera);
  const double theta = -20.0 * core::kPi / 180.0;
  const RgbImage frame = renderer.render(drawing.scene_at(theta));
  const std::filesystem::path golden =
      std::filesystem::path(GYRORIG_TEST_DATA_DIR) / "renders_golden_paper_idg300.png";
  if (const char* regen = std::getenv("GYRORIG_REGENERATE_GOLDEN"); regen && *regen == '1') {
    std::ofstream(golden, std::ios::binary) << encode_png(frame, {9, PngFilter::kAdaptive});
    GTEST_SKIP() << "wrote " << golden;
  }
  const RgbImage want = read_png(golden);
  ASSERT_EQ(want.width, frame.width);
  ASSERT_EQ(want.height, frame.height);
  const test::ImageDifference d = image_difference(frame, want);
  EXPECT_TRUE(same_frame(d)) << "mean " << d.mean_abs << ", far " << d.fraction_far;

  // The tolerance is tight enough to see a small real change.
  const RgbImage turned = renderer.render(drawing.scene_at(theta + 0.3 * core::kPi / 180.0));
  const test::ImageDifference t = image_difference(turned, want);
  EXPECT_FALSE(same_frame(t)) << "mean " << t.mean_abs << ", far " << t.fraction_far;
}

}  // namespace
}  // namespace gyrorig::renders
