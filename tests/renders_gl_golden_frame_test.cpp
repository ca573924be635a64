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

namespace gyrorig::renders {
namespace {

// Golden frame: tolerances. The same Mesa build draws the same bytes (the renderer test
// checks that); another llvmpipe build (LLVM version, SIMD width) may round shading by a
// level or two and flip the coverage of a few edge samples. So: the mean absolute difference
// at most 0.25 levels (a level on every pixel of the rig, which covers under a fifth of the
// frame), and at most 0.05 % of the pixels (150) off by more than 16 levels. The rig is thin
// in the frame, so a real geometric change moves few pixels: turning the pendulum by 0.3 deg
// (1.5 px at the bob) must break the second bound, and it is checked that it does.
struct Difference {
  double mean_abs = 0.0;
  double fraction_far = 0.0;
};

Difference compare(const RgbImage& a, const RgbImage& b) {
  Difference d;
  std::size_t far = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    int worst = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const int e = std::abs(int(a.rgb[i + k]) - int(b.rgb[i + k]));
      sum += e;
      worst = std::max(worst, e);
    }
    far += worst > 16;
  }
  d.mean_abs = sum / static_cast<double>(a.rgb.size());
  d.fraction_far = static_cast<double>(far) / static_cast<double>(a.rgb.size() / 3);
  return d;
}

bool within_tolerance(const Difference& d) {
  return d.mean_abs <= 0.25 && d.fraction_far <= 0.0005;
}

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
  const Difference d = compare(frame, want);
  EXPECT_TRUE(within_tolerance(d)) << "mean " << d.mean_abs << ", far " << d.fraction_far;

  // The tolerance is tight enough to see a small real change.
  const RgbImage turned = renderer.render(drawing.scene_at(theta + 0.3 * core::kPi / 180.0));
  const Difference t = compare(turned, want);
  EXPECT_FALSE(within_tolerance(t)) << "mean " << t.mean_abs << ", far " << t.fraction_far;
}

}  // namespace
}  // namespace gyrorig::renders
