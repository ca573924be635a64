// An output path that exists and is not a regular file is refused, never replaced (issue 19):
// the atomic writer and an output folder's publish leave a FIFO, a symlink or a folder as
// they were. (A device is the same case; a test must not risk replacing /dev/null, so it is
// only examined.)
#include "gyrorig/io/output_path.hpp"

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::io {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::TempDir;

// A FIFO, a symlink to a file and a folder under `dir`.
std::vector<fs::path> not_regular(const fs::path& dir) {
  const fs::path fifo = dir / "fifo", link = dir / "link", folder = dir / "folder";
  EXPECT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  testing::write_text(dir / "target", "keep\n");
  fs::create_symlink("target", link);
  fs::create_directory(folder);
  return {fifo, link, folder};
}

void expect_unchanged(const fs::path& dir) {
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir / "fifo")));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link")));
  EXPECT_TRUE(fs::is_directory(fs::symlink_status(dir / "folder")));
  EXPECT_EQ(read_text(dir / "target"), "keep\n");
}

TEST(OutputPath, OnlyAnAbsentPathOrARegularFileMayBeReplaced) {
  const TempDir tmp("output_path");
  EXPECT_EQ(replace_problem(tmp.path() / "new.json"), "");
  testing::write_text(tmp.path() / "old.json", "{}");
  EXPECT_EQ(replace_problem(tmp.path() / "old.json"), "");
  const auto paths = not_regular(tmp.path());
  EXPECT_EQ(replace_problem(paths[0]).rfind("is a FIFO, not a regular file", 0), 0u);
  EXPECT_EQ(replace_problem(paths[1]).rfind("is a symbolic link, not a regular file", 0), 0u);
  EXPECT_EQ(replace_problem(paths[2]).rfind("is a folder, not a regular file", 0), 0u);
  EXPECT_EQ(replace_problem("/dev/null").rfind("is a character device, not a regular file", 0), 0u);
}

TEST(OutputPath, TheAtomicWriterRefusesWhatIsNotARegularFile) {
  const TempDir tmp("output_path_write");
  for (const auto& p : not_regular(tmp.path())) {
    try {
      write_file_atomic(p, "x\n");
      ADD_FAILURE() << p << " was replaced";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(p.string() + ": is "), std::string::npos) << e.what();
    }
  }
  expect_unchanged(tmp.path());
  EXPECT_FALSE(fs::exists(tmp.path() / "folder" / "x"));
}

TEST(OutputPath, PublishRefusesBeforeItMovesAnything) {
  const TempDir tmp("output_path_publish");
  not_regular(tmp.path());
  for (const char* name : {"fifo", "link", "folder"}) {
    {
      OutputFolder f(tmp.path(), "calibrate");
      testing::write_text(f.staging() / "a.json", "{}\n");
      testing::write_text(f.staging() / name, "x\n");
      EXPECT_THROW(f.publish(), core::InputError) << name;
    }
    // Refused before the publishing marker: the folder is as it was, and readable.
    EXPECT_FALSE(fs::exists(tmp.path() / "a.json")) << name;
    EXPECT_FALSE(fs::exists(tmp.path() / kPublishingMarker)) << name;
    expect_unchanged(tmp.path());
  }
}

}  // namespace
}  // namespace gyrorig::io
