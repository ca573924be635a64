// A scene file is refused early and clearly (issue 9): over 1 MiB (a 58 MB file of unknown keys
// took 35 s and 2.8 GB before), not a regular file, or nested deeper than yaml-cpp goes
// (which said only "bad file").
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/scene/scene.hpp"

namespace gyrorig::scene {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("gyrorig_scene_limits_" + std::to_string(::getpid()) + name);
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& file) {
  try {
    load_scene(file);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneLimits, AHugeSceneIsRefusedByItsSizeBeforeParsing) {
  std::string text = "scene: {name: x}\n";
  for (int i = 0; text.size() <= core::kMaxSmallFileBytes; ++i) {
    text += "unknown_" + std::to_string(i) + ": 1\n";
  }
  const fs::path f = scratch("huge.yaml", text);
  EXPECT_EQ(error_of(f), f.string() + ": is " + std::to_string(text.size()) +
                             " bytes, more than the limit of 1 MiB for this kind of file "
                             "(docs/formats.md, Limits); give a scene");
  fs::remove(f);
}

TEST(SceneLimits, ADeviceIsNotAScene) {
  EXPECT_EQ(error_of("/dev/zero"),
            "/dev/zero: is not a regular file (a device, FIFO or socket); give a scene");
}

TEST(SceneLimits, DeepNestingSaysSo) {
  const fs::path f = scratch(
      "deep.yaml", "scene: {name: x}\na: " + std::string(600, '[') + std::string(600, ']') + "\n");
  const std::string msg = error_of(f);
  EXPECT_EQ(msg.rfind(f.string() + ":2: nested more than", 0), 0u) << msg;
  EXPECT_NE(msg.find("levels deep"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("bad file"), std::string::npos) << msg;
  fs::remove(f);
}

TEST(SceneLimits, ALoggerFasterThanTheTruthTraceNamesItsKey) {
  // It blamed --truth-rate, an option nobody gave.
  const fs::path f =
      scratch("rate.yaml", "scene: {name: x}\nsensors:\n  logger:\n    sample_rate_Hz: 1e9\n");
  EXPECT_EQ(error_of(f), f.string() +
                             ":4: sensors.logger.sample_rate_Hz: the logger's 1e+09 Hz must "
                             "be at most the truth trace's trial.internal_rate_Hz = 2000 Hz, "
                             "which it samples");
  fs::remove(f);
}

TEST(SceneLimits, AStringThatIsNotUtf8IsRefusedByItsKey) {
  // It crashed the JSON writer after four files were written.
  const fs::path f = scratch("latin1.yaml", "scene:\n  name: caf\xE9\n");
  EXPECT_EQ(error_of(f), f.string() +
                             ":2: scene.name: byte 0xE9 at offset 3 is not UTF-8; save "
                             "the scene as UTF-8");
  const fs::path g = scratch("latin1_part.yaml",
                             "scene: {name: x}\nrig:\n  dead_weights:\n"
                             "    - {name: \"w\xFF\", mass_kg: 0.1}\n");
  EXPECT_EQ(error_of(g), g.string() +
                             ":4: rig.dead_weights[0].name: byte 0xFF at offset 1 is not "
                             "UTF-8; save the scene as UTF-8");
  fs::remove(f);
  fs::remove(g);
}

TEST(SceneLimits, ALongBadValueIsEchoedCut) {
  const fs::path f =
      scratch("long.yaml",
              "scene: {name: x}\nrig:\n  bob:\n    mass_kg: " + std::string(100'000, 'x') + "\n");
  EXPECT_EQ(error_of(f), f.string() + ":4: rig.bob.mass_kg: expected a number, got '" +
                             std::string(core::kMaxEchoChars, 'x') + "…'");
  fs::remove(f);
}

TEST(SceneLimits, ABadSetValueIsTheSetsNotTheFileLine) {
  // It named the file's line of the key it replaced.
  try {
    load_scene(default_scene_path(), {"rig.bob.mass_kg=abc"});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              default_scene_path() + " (--set): rig.bob.mass_kg: expected a number, got 'abc'");
  }
}

}  // namespace
}  // namespace gyrorig::scene
