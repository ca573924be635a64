// Each command's output folder is published whole or not at all (issue 9), checked on the
// binary as a user runs it: a failing or interrupted run leaves nothing, a full disk is an
// error with nothing published, a second run into the folder is refused, a new simulation
// removes the old calibration, and calibrate --camera refuses frames of another trial.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/sha256.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run_gyrorig;
using testing::TempDir;

const std::string kShort = " --no-figures --set trial.max_duration_s=8 --set trial.rest_s=1";

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(Publish, AFailedRunLeavesNoFolderAndAnOldFolderUntouched) {
  const TempDir tmp("pub_fail");
  const fs::path fresh = tmp.path() / "fresh";
  auto r = run_gyrorig("run --no-frames --out " + fresh.string() + " --set trial.release_deg=0");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(fresh));
  r = run_gyrorig("render --out " + fresh.string() + " --fps -5");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(fresh));

  // run fails in the calibration, after its simulation has written its files to staging.
  const fs::path old = tmp.path() / "old";
  ASSERT_EQ(run_gyrorig("run --no-frames --out " + old.string() + kShort).status, 0);
  const std::string manifest = io::sha256_file(old / io::kManifestJson);
  const fs::path recording = old / "paper_idg300" / io::kRecordingCsv;
  const std::string recorded = io::sha256_file(recording);
  r = run_gyrorig("run --no-frames --out " + old.string() + kShort + " --set trial.release_deg=0");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(io::sha256_file(old / io::kManifestJson), manifest);
  EXPECT_EQ(io::sha256_file(recording), recorded);
}

TEST(Publish, ANewSimulationRemovesTheCalibrationOfTheOldOne) {
  const TempDir tmp("pub_resim");
  const std::string dir = tmp.str();
  ASSERT_EQ(run_gyrorig("simulate --out " + dir + kShort).status, 0);
  ASSERT_EQ(run_gyrorig("calibrate -q " + dir).status, 0);
  ASSERT_TRUE(fs::exists(tmp.path() / "fig4_idg300_gyro_y.png"));
  ASSERT_TRUE(fs::exists(tmp.path() / io::kCalibrationJson));
  ASSERT_EQ(run_gyrorig("simulate --out " + dir + kShort + " --seed 9").status, 0);
  EXPECT_FALSE(fs::exists(tmp.path() / io::kCalibrationJson));
  EXPECT_FALSE(fs::exists(tmp.path() / "fig4_idg300_gyro_y.png"));
  EXPECT_FALSE(fs::exists(tmp.path() / "fig3_pot_static.png"));
  EXPECT_TRUE(has(read_text(tmp.path() / io::kSceneYaml), "seed: 9"));
}

TEST(Publish, ASecondRunIntoALockedFolderIsRefused) {
  const TempDir tmp("pub_lock");
  const int fd = ::open(tmp.path().c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as a run in progress holds it
  const auto r = run_gyrorig("simulate --out " + tmp.str() + kShort);
  ::close(fd);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "another gyrorig run is writing into this folder")) << r.err;
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

TEST(Publish, AFullDiskIsAFailureWithNothingPublished) {
  const TempDir tmp("pub_full");
  const std::string dir = tmp.str();
  ASSERT_EQ(run_gyrorig("simulate --out " + dir + kShort).status, 0);
  const std::string manifest = io::sha256_file(tmp.path() / io::kManifestJson);
  // Files over 100 KiB fail with EFBIG, as a full disk fails with ENOSPC: gyrorig ignores
  // SIGXFSZ, which would otherwise kill it mid-write (status 153, no word of the file).
  // calibration.json fits, the PLplot figures do not; PLplot reports nothing itself.
  const std::string limit = "ulimit -f 100;";
  auto r = run_gyrorig("calibrate -q " + dir, limit);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, ".png: File too large (the file size limit, ulimit -f, is ")) << r.err;
  EXPECT_FALSE(fs::exists(tmp.path() / io::kCalibrationJson));
  EXPECT_EQ(io::sha256_file(tmp.path() / io::kManifestJson), manifest);
  // The CSV writers check every write too: truth.csv is over the limit.
  const fs::path fresh = tmp.path() / "fresh";
  r = run_gyrorig("simulate --out " + fresh.string() + kShort, limit);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "truth.csv: File too large")) << r.err;
  EXPECT_FALSE(fs::exists(fresh));
}

TEST(Publish, EveryCommandUnderAFileSizeLimitNamesTheFileAndPublishesNothing) {
  const TempDir tmp("pub_fsize");
  // 20 blocks (of 512 bytes under /bin/sh): past a figure or a frame, under the CSVs.
  const std::string limit = "ulimit -f 20;";
  const fs::path sweep = tmp.path() / "tiny.yaml";
  testing::write_text(sweep, "sweep: {name: tiny}\nbase: " GYRORIG_TEST_DATA_DIR
                             "/../../scenes/paper_idg300.yaml\nseeds: 1\n"
                             "grid:\n  trial.stop_amplitude_deg: [10, 20]\n");
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {"sweep " + sweep.string(), ".png: File too large"},
      {"render --duration 1 --fps 2", ".png: File too large"},
  };
  int n = 0;
  for (const auto& c : cases) {
    const fs::path out = tmp.path() / std::to_string(n++);
    const auto r = run_gyrorig(c.args + " --out " + out.string(), limit);
    EXPECT_EQ(r.status, 1) << c.args << "\n" << r.err;
    EXPECT_TRUE(has(r.err, c.says)) << c.args << "\n" << r.err;
    // Nothing published; a sweep keeps its journal to resume from.
    EXPECT_FALSE(fs::exists(out / io::kManifestJson)) << c.args;
  }
}

TEST(Publish, AnInterruptedRunPublishesNothingAndSaysSo) {
  const TempDir tmp("pub_sigint");
  const fs::path out = tmp.path() / "out";
  // A render of a few seconds, interrupted after one: far from done on any machine.
  const std::string cmd = std::string(GYRORIG_BINARY) + " render --out " + out.string() +
                          " --duration 20 --fps 30 2>" + (tmp.path() / "err").string() +
                          " & p=$!; sleep 1; kill -INT $p; wait $p; echo $?";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buf[64] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, pipe);
  ::pclose(pipe);
  EXPECT_EQ(std::string(buf, n), "130\n");
  EXPECT_TRUE(has(read_text(tmp.path() / "err"), "interrupted; nothing was published"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(Publish, CalibrateRefusesAFolderWhosePublishWasInterrupted) {
  const TempDir tmp("pub_marker");
  ASSERT_EQ(run_gyrorig("simulate --out " + tmp.str() + kShort).status, 0);
  std::ofstream(tmp.path() / io::kPublishingMarker) << "simulate\n";
  const auto r = run_gyrorig("calibrate -q " + tmp.str());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "interrupted while publishing")) << r.err;
}

TEST(Publish, CalibrateCameraRefusesFramesOfAnotherTrial) {
  const TempDir tmp("pub_camera");
  const fs::path a = tmp.path() / "a", b = tmp.path() / "b";
  const std::string small = " --width 160 --height 120 --duration 1 --fps 5";
  ASSERT_EQ(run_gyrorig("simulate --out " + a.string() + kShort).status, 0);
  ASSERT_EQ(run_gyrorig("render --out " + b.string() + small + " --set trial.release_deg=-30" +
                        " --set trial.max_duration_s=8 --set trial.rest_s=1")
                .status,
            0);
  // Frames copied in by hand: nothing in a's manifest vouches for them.
  for (const char* f : {"camera.json", "frames.csv"}) fs::copy_file(b / f, a / f);
  fs::copy(b / "frames", a / "frames");
  auto r = run_gyrorig("calibrate -q --camera --no-figures " + a.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "was not published by gyrorig with the folder's recording.csv")) << r.err;

  // Rendered here from the recording's own scene: accepted by the check...
  ASSERT_EQ(
      run_gyrorig("render --out " + a.string() + small + " " + (a / "scene.yaml").string()).status,
      0);
  ASSERT_TRUE(fs::exists(a / io::kRecordingCsv));  // the same scene keeps the recording
  r = run_gyrorig("calibrate -q --camera --no-figures " + a.string());
  EXPECT_FALSE(has(r.err, "another trial")) << r.err;
  EXPECT_FALSE(has(r.err, "published")) << r.err;
  // ...until a frame of another trial replaces one of them.
  fs::copy_file(b / "frames" / "frame_00002.png", a / "frames" / "frame_00002.png",
                fs::copy_options::overwrite_existing);
  r = run_gyrorig("calibrate -q --camera --no-figures " + a.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "frame_00002.png is not the file gyrorig published here")) << r.err;

  // A render of another scene is a new trial: the old recording goes with it.
  ASSERT_EQ(
      run_gyrorig("render --out " + a.string() + small + " --set trial.release_deg=-30").status, 0);
  EXPECT_FALSE(fs::exists(a / io::kRecordingCsv));
}

}  // namespace
}  // namespace gyrorig
