// `gyrorig dataset verify`: a changed byte in any listed file, a listed file missing or
// replaced by a symlink, and any file the manifest does not list are each named, exit 1; what
// a killed run left (its journal, its staging folder) is named as a note.
#include <gtest/gtest.h>

#include "dataset_fixture.hpp"

namespace gyrorig::testing {
namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(DatasetVerify, FindsASingleFlippedByteAndNamesTheFile) {
  const auto& d = small_dataset();
  ASSERT_EQ(d.run_one.status, 0) << d.run_one.err;
  TempDir copy("dataset_verify");
  std::filesystem::copy(d.one, copy.path() / "ds", std::filesystem::copy_options::recursive);
  const auto ok = run_gyrorig("dataset verify " + (copy.path() / "ds").string());
  EXPECT_EQ(ok.status, 0) << ok.err;
  for (const char* file : {"dataset.h5", "csv/trials/000002/truth.csv", "DATASHEET.md"}) {
    const auto p = copy.path() / "ds" / file;
    std::string bytes = read_text(p);
    const std::size_t at = bytes.size() / 2;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x01);
    write_text(p, bytes);
    const auto r = run_gyrorig("dataset verify " + (copy.path() / "ds").string());
    EXPECT_EQ(r.status, 1) << file;
    EXPECT_NE(r.err.find(std::string(file) + ": sha256"), std::string::npos) << r.err;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x01);  // restored: the next file alone differs
    write_text(p, bytes);
  }
}

TEST(DatasetVerify, NamesEveryFileAddedOrMissingAndAListedFileMadeASymlink) {
  const auto& d = small_dataset();
  ASSERT_EQ(d.run_one.status, 0) << d.run_one.err;
  TempDir copy("dataset_verify_added");
  const fs::path ds = copy.path() / "ds";
  fs::copy(d.one, ds, fs::copy_options::recursive);
  // What a killed run keeps beside the published dataset is named, but no problem.
  write_text(ds / ".gyrorig-dataset-journal.records", "x\n");
  write_text(ds / ".gyrorig-staging-999/csv/index.csv", "x\n");
  const auto killed = run_gyrorig("dataset verify " + ds.string());
  EXPECT_EQ(killed.status, 0) << killed.err;
  EXPECT_TRUE(has(killed.err, "note: .gyrorig-dataset-journal.records: kept by a run"))
      << killed.err;
  EXPECT_TRUE(has(killed.err, "note: .gyrorig-staging-999: kept by a run")) << killed.err;
  // Added files, where a reader of the CSV layout or of the folder would take them as data.
  write_text(ds / "csv/trials/000000/evil.csv", "t_s\n0\n");
  write_text(ds / "notes.txt", "x\n");
  fs::create_directories(ds / "csv/empty");
  // A listed file moved away and replaced by a symlink to its own bytes, another removed.
  fs::rename(ds / "csv/trials/000001/truth.csv", copy.path() / "truth.csv");
  fs::create_symlink(copy.path() / "truth.csv", ds / "csv/trials/000001/truth.csv");
  fs::remove(ds / "csv/trials/000002/labels.csv");
  const auto r = run_gyrorig("dataset verify " + ds.string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "csv/trials/000000/evil.csv: not listed by manifest.json")) << r.err;
  EXPECT_TRUE(has(r.err, "notes.txt: not listed by manifest.json")) << r.err;
  EXPECT_TRUE(has(r.err, "csv/empty/: an empty folder")) << r.err;
  EXPECT_TRUE(has(r.err, "csv/trials/000001/truth.csv: not a regular file")) << r.err;
  EXPECT_TRUE(has(r.err, "csv/trials/000002/labels.csv: missing")) << r.err;
  EXPECT_TRUE(has(r.err, "5 problem(s)")) << r.err;
}

}  // namespace
}  // namespace gyrorig::testing
