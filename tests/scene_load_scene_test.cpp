#include "gyrorig/scene/scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/run_gyrorig.hpp"

namespace gyrorig::scene {
namespace {

std::vector<std::string> scene_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(GYRORIG_SCENES_DIR)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// In a folder of this process's own (removed at exit), so parallel runs of the suite do not
// share a file and nothing is left in /tmp.
std::string temp_file(const std::string& name, const std::string& text) {
  static const testing::TempDir dir("load_scene");
  const auto p = dir.path() / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(LoadScene, EveryShippedSceneValidates) {
  const auto files = scene_files();
  ASSERT_GE(files.size(), 5u);  // the YR and XR scenes of both boards, and the dead weights
  for (const auto& f : files) {
    EXPECT_NO_THROW(load_scene(f)) << f;
  }
}

TEST(LoadScene, DefaultIsThePapersRigWithTheIdg300) {
  const Scene s = load_scene(default_scene_path());
  EXPECT_EQ(s.rig.imu.board, "idg300");
  EXPECT_DOUBLE_EQ(s.trial.release_deg, -40.0);
  EXPECT_DOUBLE_EQ(s.sensors.logger.sample_rate_Hz, 200.0);
}

// The resolved scene is a fixed point: loading it gives the same resolved text, so a run
// repeated from scene.yaml uses every number the first run used.
TEST(LoadScene, ResolvedSceneReloadsToItself) {
  const auto files = scene_files();
  ASSERT_GE(files.size(), 5u);  // the five shipped scenes, so the loop checks something
  for (const auto& f : files) {
    const Scene first = load_scene(f, {"trial.rest_s=2.5"});
    const std::string path = temp_file("gyrorig_resolved.yaml", first.resolved_yaml);
    const Scene again = load_scene(path);
    EXPECT_EQ(first.resolved_yaml, again.resolved_yaml) << f;
    EXPECT_DOUBLE_EQ(again.trial.rest_s, 2.5);
  }
}

TEST(LoadScene, OverridesReachTheStructs) {
  const Scene s = load_scene(default_scene_path(), {"rig.pivot.viscous_Nms_per_rad=0", "seed=42",
                                                    "trial.release_deg=-30"});
  EXPECT_EQ(s.rig.pivot.viscous_Nms_per_rad, 0.0);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.trial.release_deg, -30.0);
}

TEST(LoadScene, MissingFileAndSyntaxErrorsNameTheFileAndLine) {
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.yaml:0: cannot open the scene file");
  }
  const std::string bad = temp_file("gyrorig_syntax.yaml", "scene:\n  name: x\n  bad: [1, 2\n");
  try {
    load_scene(bad);
    FAIL();
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(bad + ":", 0), 0u) << msg;
    EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
  }
}

TEST(LoadScene, UnknownTopLevelSectionIsRejected) {
  const std::string f = temp_file("gyrorig_unknown.yaml", "scene: {name: x}\nsensor: {}\n");
  try {
    load_scene(f);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              f + ":2: sensor: unknown key (check the spelling; scenes/README.md lists every key)");
  }
}

// The name is `gyrorig run`'s output folder: a path there would write outside --out.
TEST(LoadScene, ANameThatIsAPathIsRejectedWithItsLine) {
  const std::string f =
      temp_file("gyrorig_escape.yaml", "seed: 3\nscene:\n  name: \"../../escape\"\n");
  try {
    load_scene(f);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(f + ":3: scene.name: '../../escape' must be a plain", 0),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace gyrorig::scene
