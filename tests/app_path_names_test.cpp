// Names that become paths are plain file names (issue 9): a scene name or a gyro name that
// would write outside --out is refused with exit status 2, naming the key, and nothing is
// written.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/run_gyrorig.hpp"

namespace gyrorig {
namespace {

using testing::run_gyrorig;
using testing::TempDir;
namespace fs = std::filesystem;

TEST(PathNames, RunRefusesASceneNameOutsideTheOutputFolder) {
  const TempDir dir("path_names");
  const fs::path out = dir.path() / "a" / "b";
  for (const char* name : {"../../escape", "/tmp/x", ".", "''"}) {
    const auto r = run_gyrorig("run --no-frames --no-figures --out " + out.string() +
                               " --set 'scene.name=" + name + "'");
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find("scene.name"), std::string::npos) << r.err;
  }
  // Nothing anywhere under the scratch folder: no escape, and no half-made output folder.
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(PathNames, CalibrateRefusesAGyroNameThatIsAPath) {
  const TempDir dir("path_gyro");
  const auto sim = run_gyrorig("simulate --no-figures --set trial.max_duration_s=20 --out " +
                               dir.path().string());
  ASSERT_EQ(sim.status, 0) << sim.err;
  const auto r =
      run_gyrorig("calibrate " + dir.path().string() + " --gyro ../../evil=idg300_gyro_y_V");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("gyro name '../../evil'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "calibration.json"));
  EXPECT_FALSE(fs::exists(dir.path().parent_path().parent_path() / "fig4_evil.png"));
}

}  // namespace
}  // namespace gyrorig
