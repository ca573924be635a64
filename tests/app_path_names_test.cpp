// Names that become paths are plain file names (issue 9): a scene name or a gyro name that
// would write outside --out is refused with exit status 2, naming the key, and nothing is
// written.
#include <sys/stat.h>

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

// calibrate -o and validate --junit, the command line's single-file outputs, on a FIFO and a
// symlink: refused with exit 2 before any work, the path left as it was (issue 19).
TEST(PathNames, AFileOutputThatIsNotARegularFileIsRefusedNotReplaced) {
  const TempDir dir("path_not_regular");
  const fs::path sim = dir.path() / "sim";
  ASSERT_EQ(run_gyrorig("simulate --no-figures --set trial.max_duration_s=20 --out " + sim.string())
                .status,
            0);
  const fs::path fifo = dir.path() / "fifo", link = dir.path() / "link";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  testing::write_text(dir.path() / "target", "keep\n");
  fs::create_symlink("target", link);
  testing::write_text(dir.path() / "s.yaml", "suite: {name: t}\ncases:\n  - name: a\n    scene: " +
                                                 (sim / "scene.yaml").string() +
                                                 "\n    set: {calibrate.bootstrap_replicates: 20}\n"
                                                 "    expect: {polarity: normal}\n");
  for (const fs::path& p : {fifo, link}) {
    for (const std::string& cmd :
         {"calibrate " + sim.string() + " --no-figures -q -o " + p.string(),
          "validate " + (dir.path() / "s.yaml").string() + " --junit " + p.string()}) {
      const auto r = run_gyrorig(cmd);
      EXPECT_EQ(r.status, 2) << cmd << ": " << r.err;
      EXPECT_NE(r.err.find(", not a regular file"), std::string::npos) << r.err;
    }
  }
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(testing::read_text(dir.path() / "target"), "keep\n");
}

}  // namespace
}  // namespace gyrorig
