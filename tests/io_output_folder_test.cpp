// The output folder as a transaction (issue 9): nothing is visible before publish(), a run
// that is abandoned leaves the folder as it was (or removes it if it made it), the manifest
// lists exactly the files of each run, a superseded run's files go, the lock keeps a second
// writer out, and what a killed run left is cleaned.
#include "gyrorig/io/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/interrupt.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/sha256.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
const auto put = testing::write_text;

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.push_back(fs::relative(e.path(), dir).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(OutputFolder, NothingIsVisibleUntilPublishedAndTheManifestListsTheRun) {
  const TempDir tmp("of_publish");
  const fs::path dir = tmp.path() / "out";
  {
    OutputFolder f(dir, "simulate");
    put(f.staging() / "a.csv", "1,2\n");
    put(f.staging() / "frames" / "f0.png", "png");
    f.add_input("physics_sha256", sha256_hex("rig"));
    // Only the hidden staging folder exists before publish.
    ASSERT_EQ(listing(dir).size(), 4u);  // the staging folder, its two files and subfolder
    EXPECT_EQ(listing(dir)[0].rfind(".gyrorig-staging-", 0), 0u);
    const Manifest& m = f.publish();
    ASSERT_EQ(m.runs.size(), 1u);
    EXPECT_EQ(m.runs[0].command, "simulate");
    ASSERT_EQ(m.runs[0].files.size(), 2u);
    EXPECT_EQ(m.runs[0].files[0].path, "a.csv");
    EXPECT_EQ(m.runs[0].files[0].bytes, 4u);
    EXPECT_EQ(m.runs[0].files[0].sha256, sha256_hex("1,2\n"));
    EXPECT_EQ(m.runs[0].files[1].path, "frames/f0.png");
  }
  EXPECT_EQ(listing(dir),
            (std::vector<std::string>{"a.csv", "frames", "frames/f0.png", kManifestJson}));
  const auto back = read_manifest(dir);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back->runs[0].input("physics_sha256"), sha256_hex("rig"));
  EXPECT_EQ(back->gyrorig_version, "0.1.0");
}

TEST(OutputFolder, AnAbandonedRunLeavesTheFolderAsItWasOrRemovesTheOneItMade) {
  const TempDir tmp("of_abandon");
  const fs::path made = tmp.path() / "new" / "deeper";
  {
    OutputFolder f(made, "simulate");
    put(f.staging() / "x.csv", "x");
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "new"));  // both folders it created are gone

  const fs::path dir = tmp.path() / "old";
  {
    OutputFolder f(dir, "simulate");
    put(f.staging() / "x.csv", "first");
    f.publish();
  }
  const std::string before = testing::read_text(dir / kManifestJson);
  {
    OutputFolder f(dir, "simulate");
    put(f.staging() / "x.csv", "second");
    put(f.staging() / "y.csv", "second");
  }
  EXPECT_EQ(testing::read_text(dir / "x.csv"), "first");
  EXPECT_FALSE(fs::exists(dir / "y.csv"));
  EXPECT_EQ(testing::read_text(dir / kManifestJson), before);
  EXPECT_EQ(listing(dir).size(), 2u);
}

TEST(OutputFolder, ARunReplacesWhatItSupersedesAndKeepsTheRest) {
  const TempDir tmp("of_supersede");
  const fs::path dir = tmp.path();
  put(dir / "user_notes.txt", "mine");  // never listed: never touched
  {
    OutputFolder f(dir, "simulate");
    put(f.staging() / "recording.csv", "r1");
    put(f.staging() / "frames" / "a.png", "a");
    f.publish();
  }
  {
    OutputFolder f(dir, "calibrate");
    put(f.staging() / "calibration.json", "c1");
    put(f.staging() / "fig4_old.png", "old");
    f.publish();
  }
  {
    OutputFolder f(dir, "calibrate");  // its own previous run goes: fig4_old.png with it
    put(f.staging() / "calibration.json", "c2");
    const Manifest& m = f.publish();
    ASSERT_EQ(m.runs.size(), 2u);
    EXPECT_EQ(m.runs[0].command, "simulate");
    EXPECT_EQ(m.runs[1].files.size(), 1u);
  }
  EXPECT_FALSE(fs::exists(dir / "fig4_old.png"));
  EXPECT_EQ(testing::read_text(dir / "recording.csv"), "r1");
  {
    OutputFolder f(dir, "simulate", {"--out", {"*"}});  // a new trial: everything goes
    put(f.staging() / "recording.csv", "r2");
    const Manifest& m = f.publish();
    ASSERT_EQ(m.runs.size(), 1u);
  }
  EXPECT_FALSE(fs::exists(dir / "calibration.json"));
  EXPECT_FALSE(fs::exists(dir / "frames"));  // emptied, so removed
  EXPECT_EQ(testing::read_text(dir / "user_notes.txt"), "mine");
  EXPECT_EQ(listing(dir),
            (std::vector<std::string>{kManifestJson, "recording.csv", "user_notes.txt"}));
}

TEST(OutputFolder, ASecondWriterIsRefusedWhileTheFolderIsLocked) {
  const TempDir tmp("of_lock");
  OutputFolder first(tmp.path(), "simulate");
  try {
    OutputFolder second(tmp.path(), "simulate", {"--out", {}});
    FAIL() << "a second writer got the folder";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another gyrorig run is writing into this folder"),
              std::string::npos)
        << e.what();
  }
}

TEST(OutputFolder, WhatAKilledRunLeftIsRemoved) {
  const TempDir tmp("of_stale");
  const fs::path dir = tmp.path();
  {
    OutputFolder f(dir, "simulate");
    put(f.staging() / "frames" / "frame_00000.png", "png");
    f.publish();
  }
  put(dir / ".gyrorig-staging-999999" / "truth.csv", "half");
  put(dir / "truth.csv.tmp.4242", "half");
  put(dir / "frames" / "frame_00001.png.tmp.4242.png", "half");
  put(dir / "notes.tmp.txt", "a user's file that only looks like one");
  { OutputFolder f(dir, "render"); }
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"frames", "frames/frame_00000.png",
                                                    kManifestJson, "notes.tmp.txt"}));
}

TEST(OutputFolder, AnInterruptPublishesNothing) {
  const TempDir tmp("of_interrupt");
  {
    OutputFolder f(tmp.path(), "simulate");
    put(f.staging() / "x.csv", "x");
    core::request_interrupt();
    EXPECT_THROW(f.publish(), core::Interrupted);
    core::clear_interrupt();
  }
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

TEST(OutputFolder, RefusesAFileWhereTheFolderShouldBeAndAnUnwritableOne) {
  const TempDir tmp("of_refuse");
  put(tmp.path() / "file", "x");
  EXPECT_THROW(OutputFolder(tmp.path() / "file", "simulate"), core::InputError);
  EXPECT_THROW(OutputFolder(tmp.path() / "file" / "below", "simulate"), core::InputError);
  EXPECT_THROW(OutputFolder("/proc/gyrorig_cannot_be_here", "simulate"), core::InputError);
}

// Every file a batch run keeps beside what it publishes is known here, so a check of a
// published folder (dataset verify, sweep merge's check of a shard) tells them from additions.
TEST(OutputFolder, KnowsTheJournalsOfEveryBatchRun) {
  EXPECT_TRUE(is_journal_name(kSweepJournal));
  EXPECT_TRUE(is_journal_name(kDatasetJournal));
  EXPECT_FALSE(is_journal_name("results.csv"));
  EXPECT_FALSE(is_journal_name(std::string(kSweepJournal) + ".bak"));
}

}  // namespace
}  // namespace gyrorig::io
