// What the dataset folder holds besides dataset.h5: DATASHEET.md's counts and its rebuild
// command (run again, it makes the same bytes), and the CSV layout's manifest and index.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "dataset_fixture.hpp"
#include "gyrorig/dataset/trials.hpp"
#include "gyrorig/io/sha256.hpp"
#include "gyrorig/renders_gl/png.hpp"

namespace gyrorig::testing {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(DatasetBuild, TheDatasheetsRebuildCommandMakesTheSameFile) {
  const auto& d = small_dataset();
  ASSERT_EQ(d.run_two.status, 0) << d.run_two.err;
  const std::string sheet = read_text(d.two / "DATASHEET.md");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(sheet, m, std::regex("```sh\ngyrorig (dataset [^\n]*)\n```")))
      << sheet;
  std::string command = m[1];
  const std::string out = "--out " + d.two.string();
  const auto at = command.find(out);
  ASSERT_NE(at, std::string::npos) << command;
  TempDir again("dataset_again");
  command.replace(at, out.size(), "--out " + again.str());
  const auto r = run_gyrorig(command);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(read_text(again.path() / "dataset.h5") == read_text(d.two / "dataset.h5"));
  // The counts per split it states are the splits of the trials' ids.
  const auto spec = dataset::read_dataset_spec(d.spec.string());
  std::map<std::string, int> counts;
  for (std::size_t id = 0; id < spec.trials; ++id) ++counts[dataset::split_of(spec.split, id)];
  for (const auto& [split, n] : counts) {
    EXPECT_NE(sheet.find("| " + split + " | "), std::string::npos);
    EXPECT_TRUE(std::regex_search(
        sheet, std::regex("\\| " + split + " \\| [0-9.]+ \\| " + std::to_string(n) + " \\|")))
        << split;
  }
}

TEST(DatasetBuild, TheOverviewFigureHasAPanelPerDrawnParameterAndOneOfTheKcError) {
  const auto& d = small_dataset();
  ASSERT_EQ(d.run_two.status, 0) << d.run_two.err;
  const renders::RgbImage img = renders::read_png(d.two / "overview.png");
  // Three drawn parameters and the least-squares error: four panels stacked, each with its
  // bars in the figures' blue (31, 119, 180).
  std::vector<int> blue(4, 0);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      if (p[0] == 31 && p[1] == 119 && p[2] == 180)
        ++blue[static_cast<std::size_t>(4 * y / img.height)];
    }
  }
  for (int panel = 0; panel < 4; ++panel)
    EXPECT_GT(blue[static_cast<std::size_t>(panel)], 500) << panel;
  TempDir dir("dataset_no_figures");
  const auto r = run_gyrorig("dataset " + d.spec.string() + " --no-figures --out " + dir.str());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "overview.png"));
  EXPECT_TRUE(read_text(dir.path() / "dataset.h5") == read_text(d.two / "dataset.h5"));
}

TEST(DatasetBuild, TheCsvLayoutListsEveryFileWithItsHashAndATrialsRecordingAsSimulateWritesIt) {
  const auto& d = small_dataset();
  ASSERT_EQ(d.run_one.status, 0) << d.run_one.err;
  const auto csv = d.one / "csv";
  const auto manifest = lines_of(read_text(csv / "manifest.csv"));
  ASSERT_EQ(manifest.front(), "path,bytes,sha256");
  std::size_t files = 0;
  for (std::size_t i = 1; i < manifest.size(); ++i) {
    const auto c1 = manifest[i].find(','), c2 = manifest[i].rfind(',');
    const std::string path = manifest[i].substr(0, c1);
    EXPECT_EQ(io::sha256_file(csv / path), manifest[i].substr(c2 + 1)) << path;
    ++files;
  }
  EXPECT_EQ(files, 1u + 3u * 4u);  // index.csv; per trial recording, truth, labels, truth.json
  EXPECT_EQ(lines_of(read_text(csv / "index.csv")).size(), 1u + 3u);
  // Trial 2's recording.csv without its t_ns column is simulate's recording.csv.
  const auto spec = dataset::read_dataset_spec(d.spec.string());
  std::string sets;
  for (const auto& o : dataset::draw_trial(spec, 2).overrides) sets += " --set " + o;
  TempDir alone("dataset_csv_alone");
  ASSERT_EQ(run_gyrorig("simulate " + spec.base + sets + " --out " + alone.str()).status, 0);
  std::string without_ns;
  for (const auto& line : lines_of(read_text(csv / "trials/000002/recording.csv"))) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    without_ns += line.substr(0, a) + line.substr(b) + "\n";
  }
  EXPECT_TRUE(without_ns == read_text(alone.path() / "recording.csv"));
}

}  // namespace
}  // namespace gyrorig::testing

namespace gyrorig::testing {
namespace {

TEST(DatasetBuild, AFullDiskIsAFailureWithHdf5sReasonAndNothingPublished) {
  const auto& d = small_dataset();
  TempDir dir("dataset_full");
  const auto out = dir.path() / "out";
  // Files over 100 KiB fail with EFBIG (SIGXFSZ ignored, as a full disk fails with ENOSPC).
  const auto r = run_gyrorig("dataset " + d.spec.string() + " --out " + out.string(),
                             "trap '' XFSZ; ulimit -f 100;");
  // Status 1 with HDF5's reason, not a crash: HDF5's exit handler would crash on the file
  // whose close failed (SIGSEGV, status 139), so main() skips it (app/main.cpp).
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("H5Dwrite_chunk failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("dataset.h5"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "dataset.h5"));
  EXPECT_FALSE(std::filesystem::exists(out / "manifest.json"));
  // A shard writes only its journal: the same limit fails there, naming it.
  const auto shard = run_gyrorig(
      "dataset " + d.spec.string() + " --shard 1/2 --out " + (dir.path() / "shard").string(),
      "trap '' XFSZ; ulimit -f 100;");
  EXPECT_EQ(shard.status, 1) << shard.err;
  EXPECT_NE(shard.err.find(".gyrorig-dataset-journal.records: File too large"), std::string::npos)
      << shard.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "shard" / "manifest.json"));
}

}  // namespace
}  // namespace gyrorig::testing
