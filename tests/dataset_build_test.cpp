// What the dataset folder holds besides dataset.h5: DATASHEET.md's counts and its rebuild
// command (run again, it makes the same bytes), the CSV layout's manifest and index, and
// files that do not depend on the working folder or how the paths were typed.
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
  // Run in the spec's folder, into a folder of your choice.
  EXPECT_EQ(command.rfind("dataset spec.yaml --out DIR ", 0), 0u) << command;
  const std::string out = "--out DIR";
  const auto at = command.find(out);
  ASSERT_NE(at, std::string::npos) << command;
  TempDir again("dataset_again");
  command.replace(at, out.size(), "--out " + again.str());
  const auto r = run_gyrorig(command, "cd " + d.spec.parent_path().string() + ";");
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

// Four short trials, the third failing (a drawn negative damping): its reason names the
// scene too. The base scene sits in a subfolder of the spec's.
std::string paths_spec(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "scenes");
  std::filesystem::copy_file(GYRORIG_TEST_DATA_DIR "/../../scenes/paper_idg300.yaml",
                             dir / "scenes/paper_idg300.yaml");
  write_text(dir / "ds.yaml",
             "dataset: {name: paths}\nbase: scenes/paper_idg300.yaml\ntrials: 4\nseed: 8\n"
             "params:\n  trial.release_deg: {uniform: [-30, -20]}\n"
             "  trial.stop_amplitude_deg: [4]\n"
             "  rig.pivot.viscous_Nms_per_rad: {uniform: [-0.03, 0.05]}\n");
  return "ds.yaml";
}

TEST(DatasetBuild, NoFileDependsOnTheWorkingFolderOrHowThePathsWereTyped) {
  TempDir tmp("dataset_paths");
  const auto root = tmp.path();
  paths_spec(root / "spec");
  std::filesystem::create_directories(root / "elsewhere");
  const std::string in_spec = "cd " + (root / "spec").string() + ";";
  const std::string in_elsewhere = "cd " + (root / "elsewhere").string() + ";";
  auto r = run_gyrorig("dataset ds.yaml --no-figures --out ../a", in_spec);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_NE(r.out.find("1 failed"), std::string::npos) << r.out;
  r = run_gyrorig("dataset ../spec/./ds.yaml --no-figures --out ../b/", in_elsewhere);
  ASSERT_EQ(r.status, 0) << r.err;
  // Shards made from either folder, merged from a third.
  r = run_gyrorig("dataset ../spec/ds.yaml --shard 1/2 --out ../s1", in_elsewhere);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_gyrorig("dataset ds.yaml --shard 2/2 --out " + (root / "s2").string(), in_spec);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_gyrorig("dataset merge s1 s2 --no-figures --out m", "cd " + root.string() + ";");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file : {"dataset.h5", "DATASHEET.md"}) {
    const std::string a = read_text(root / "a" / file);
    ASSERT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == read_text(root / "b" / file)) << file;
    EXPECT_TRUE(a == read_text(root / "m" / file)) << file;
  }
  EXPECT_EQ(read_text(root / "a" / "DATASHEET.md").find(root.string()), std::string::npos);
}

}  // namespace
}  // namespace gyrorig::testing

namespace gyrorig::testing {
namespace {

TEST(DatasetBuild, AFileSizeLimitIsAFailureNamingTheFileAndWhyWithNothingPublished) {
  const auto& d = small_dataset();
  TempDir dir("dataset_full");
  const auto out = dir.path() / "out";
  // Files over 100 KiB fail: gyrorig ignores SIGXFSZ, so the write fails with EFBIG (as a
  // full disk fails with ENOSPC) instead of the signal killing the process mid-write.
  const auto r =
      run_gyrorig("dataset " + d.spec.string() + " --out " + out.string(), "ulimit -f 100;");
  // Status 1 with the system's reason and HDF5's, not a crash: HDF5's exit handler would
  // crash on the file whose close failed (SIGSEGV, status 139), so main() skips it
  // (app/main.cpp). The close's failure that follows is not printed as a second error.
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("dataset.h5: File too large (write_chunks: H5Dwrite_chunk failed)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("H5File::~H5File"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "dataset.h5"));
  EXPECT_FALSE(std::filesystem::exists(out / "manifest.json"));
  for (const auto& e : std::filesystem::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".gyrorig-staging-"), std::string::npos);
  // A shard writes only its journal: the same limit fails there, naming it.
  const auto shard = run_gyrorig(
      "dataset " + d.spec.string() + " --shard 1/2 --out " + (dir.path() / "shard").string(),
      "ulimit -f 100;");
  EXPECT_EQ(shard.status, 1) << shard.err;
  EXPECT_NE(shard.err.find(".gyrorig-dataset-journal.records: File too large"), std::string::npos)
      << shard.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "shard" / "manifest.json"));
}

}  // namespace
}  // namespace gyrorig::testing
