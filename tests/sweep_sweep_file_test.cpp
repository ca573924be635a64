// The sweep file reader (sweep/src/sweep_file.cpp, sweep_checks.cpp): what a good file reads
// to, and each bad one refused with its file, line, key and message before anything runs.
#include "gyrorig/sweep/sweep_file.hpp"

#include <gtest/gtest.h>

#include "gyrorig/core/interrupt.hpp"
#include "support/scene_error_of.hpp"
#include "sweep_fixtures.hpp"

namespace gyrorig::sweep {
namespace {

using testing::scene_error_of;
using testing::TempDir;
using testing::write_sweep;

std::string error_of(const std::string& body, const ReadOptions& o = {}) {
  TempDir dir("sweep_file");
  const std::string path = write_sweep(dir, body);
  const std::string e = scene_error_of([&] { read_sweep_file(path, o); });
  // The message names the file by its path; the tests read it without the folder.
  const auto at = e.find(path);
  return at == std::string::npos ? e : e.substr(0, at) + "s.yaml" + e.substr(at + path.size());
}

TEST(SweepFile, SeedsAreACountOrACountThatIsCommon) {
  TempDir dir("sweep_file");
  const SweepSpec plain = read_sweep_file(write_sweep(dir, "seeds: 4\n"));
  EXPECT_EQ(plain.seeds, 4u);
  EXPECT_FALSE(plain.common_seeds);  // today's behaviour stays the default
  const SweepSpec common =
      read_sweep_file(write_sweep(dir, "seeds: {count: 3, common: true}\n", "c.yaml"));
  EXPECT_EQ(common.seeds, 3u);
  EXPECT_TRUE(common.common_seeds);
  const SweepSpec apart =
      read_sweep_file(write_sweep(dir, "seeds: {count: 2, common: false}\n", "a.yaml"));
  EXPECT_FALSE(apart.common_seeds);
  EXPECT_EQ(read_sweep_file(write_sweep(dir, "seeds: {count: 2}\n", "n.yaml")).common_seeds, false);
}

TEST(SweepFile, AnEncoderOnTheBaseOrInTheKeysAddsItsMethods) {
  TempDir dir("sweep_file");
  const SweepSpec pot = read_sweep_file(write_sweep(dir, "seeds: 1\n"));
  EXPECT_FALSE(pot.encoder);
  for (const auto& c : metric_columns(pot.channels, pot.encoder)) {
    EXPECT_EQ(c.find("encoder"), std::string::npos) << c;  // a pot-only sweep's columns as before
  }
  // A swept sensors.encoder.* key fits an encoder on the pot's rig.
  const SweepSpec swept =
      read_sweep_file(write_sweep(dir,
                                  "seeds: 1\ngrid:\n  sensors.encoder.lines_per_rev: [500, 2500]\n"
                                  "objective: {minimize: encoder.least_squares.scale_err_pct}\n",
                                  "e.yaml"));
  EXPECT_TRUE(swept.encoder);
  EXPECT_EQ(swept.objective.column, "idg300_gyro_y.encoder.least_squares.scale_err_pct");
  const auto path = dir.path() / "b.yaml";
  std::ofstream(path) << "sweep: {name: t}\nbase: "
                      << testing::paper_scene("paper_idg300_encoder.yaml") << "\nseeds: 1\n";
  EXPECT_TRUE(read_sweep_file(path.string()).encoder);
  // Without an encoder its methods are no column, and the objective is refused.
  EXPECT_NE(error_of("objective: {minimize: encoder.least_squares.scale_err_pct}\n")
                .find("s.yaml:3: objective.minimize"),
            std::string::npos);
}

TEST(SweepFile, RefusesBadSeedsWithTheirLineAndKey) {
  EXPECT_EQ(error_of("seeds: {count: 2, common: maybe}\n"),
            "s.yaml:3: seeds.common: expected true or false, got 'maybe'");
  EXPECT_EQ(error_of("seeds: {count: 2, common: [true]}\n"),
            "s.yaml:3: seeds.common: expected true or false, got ''");
  EXPECT_EQ(error_of("seeds: {common: true}\n"), "s.yaml:3: seeds.count: required key is missing");
  EXPECT_EQ(error_of("seeds:\n  common: true\n  count: 2.5\n"),
            "s.yaml:5: seeds.count: expected a whole number, got '2.5'");
  EXPECT_EQ(error_of("seeds: {count: 0, common: true}\n"),
            "s.yaml:3: seeds.count: must be between 1 and 1000000, got 0");
  EXPECT_EQ(error_of("seeds: {count: 1000001}\n"),
            "s.yaml:3: seeds.count: must be between 1 and 1000000, got 1000001");
  EXPECT_NE(error_of("seeds:\n  count: 2\n  shared: true\n")
                .find("s.yaml:5: seeds.shared: unknown key (expected one of: common, count)"),
            std::string::npos);
  EXPECT_NE(error_of("seeds: {count: 2, count: 3}\n").find("seeds.count: given twice"),
            std::string::npos);
  EXPECT_EQ(error_of("seeds: [2]\n"), "s.yaml:3: seeds: expected a whole number, got ''");
}

TEST(SweepFile, ReadsTheIssuesExample) {
  TempDir dir("sweep_file");
  const std::string path =
      write_sweep(dir,
                  "seeds: 5\n"
                  "grid:\n"
                  "  rig.bob.mass_kg: [0.4, 0.55]\n"
                  "  trial.release_deg: {from: -20, to: -60, count: 5}\n"
                  "sample:\n"
                  "  count: 50\n"
                  "  seed: 3\n"
                  "  params:\n"
                  "    rig.pivot.viscous_Nms_per_rad: {log_uniform: [0.001, 0.1]}\n"
                  "    calibrate.cutoff_Hz: {uniform: [2, 6]}\n"
                  "objective: {minimize: least_squares.ci95_width_pct}\n");
  const SweepSpec s = read_sweep_file(path);
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.seeds, 5u);
  ASSERT_EQ(s.grid.size(), 2u);
  EXPECT_EQ(s.grid[1].key, "trial.release_deg");
  EXPECT_EQ(s.grid[1].line, 6);
  EXPECT_EQ(s.sample.method, SampleMethod::kLhs);  // the default
  EXPECT_EQ(s.sample.seed, 3u);
  EXPECT_TRUE(s.sample.params[1].is_calibration());
  EXPECT_EQ(s.grid_points(), 10u);
  EXPECT_EQ(s.sample_points(), 50u);
  EXPECT_EQ(s.cases(), 2500u);
  EXPECT_EQ(s.channels, std::vector<std::string>{"idg300_gyro_y"});
  EXPECT_EQ(s.objective.column, "idg300_gyro_y.least_squares.ci95_width_pct");
  EXPECT_TRUE(s.objective.minimize);
  EXPECT_EQ(s.base_seed, 1u);  // paper_idg300.yaml's seed
}

TEST(SweepFile, SamplePointsFollowTheMethod) {
  TempDir dir("sweep_file");
  const std::string params =
      "  params:\n    rig.pivot.coulomb_Nm: {uniform: [0, 0.002]}\n"
      "    trial.release_deg: {uniform: [-50, -30]}\n";
  const SweepSpec sobol =
      read_sweep_file(write_sweep(dir, "sample:\n  method: sobol\n  count: 8\n" + params));
  EXPECT_EQ(sobol.sample_points(), 8u * (2 + 2));
  const SweepSpec morris = read_sweep_file(
      write_sweep(dir, "sample:\n  method: morris\n  count: 5\n  levels: 6\n" + params));
  EXPECT_EQ(morris.sample_points(), 5u * (2 + 1));
  EXPECT_EQ(morris.sample.levels, 6);
  // No grid and no sample: the base scene alone, over its seeds.
  const SweepSpec none = read_sweep_file(write_sweep(dir, "seeds: 3\n"));
  EXPECT_EQ(none.cases(), 3u);
  EXPECT_EQ(none.objective.column, "idg300_gyro_y.least_squares.scale_err_pct");
}

TEST(SweepFile, BaseIsRelativeToTheSweepFile) {
  TempDir dir("sweep_file");
  std::filesystem::copy_file(testing::paper_scene(), dir.path() / "scene.yaml");
  std::filesystem::create_directories(dir.path() / "sweeps");
  std::ofstream(dir.path() / "sweeps" / "s.yaml") << "sweep: {name: rel}\nbase: ../scene.yaml\n";
  const SweepSpec s = read_sweep_file((dir.path() / "sweeps" / "s.yaml").string());
  EXPECT_TRUE(std::filesystem::equivalent(s.base, dir.path() / "scene.yaml"));
}

TEST(SweepFile, BadFilesAreRefusedWithLineAndKey) {
  EXPECT_EQ(error_of("grid:\n  rig.bob.massx_kg: [1]\n")
                .rfind("s.yaml:4: grid.rig.bob.massx_kg: at 1: ", 0),
            0u);
  EXPECT_NE(error_of("grid:\n  rig.bob.massx_kg: [1]\n").find("unknown key"), std::string::npos);
  EXPECT_NE(
      error_of("grid:\n  rig.bob.mass_kg: [1, -1]\n").find("s.yaml:4: grid.rig.bob.mass_kg: at -1"),
      std::string::npos);
  EXPECT_EQ(error_of("grid:\n  rig.bob.mass_kg: []\n"),
            "s.yaml:4: grid.rig.bob.mass_kg: the list of values is empty: give at least one");
  EXPECT_NE(error_of("grid:\n  trial.release_deg: {from: -20, to: -60, count: 0}\n")
                .find("s.yaml:4: grid.trial.release_deg.count: must be between 1"),
            std::string::npos);
  EXPECT_NE(error_of("grid:\n  trial.release_deg: {from: -20, to: -20, count: 3}\n")
                .find("from equals to"),
            std::string::npos);
  EXPECT_NE(error_of("sample:\n  count: 4\n  params:\n    rig.bob.mass_kg: {uniform: [1, 0.5]}\n")
                .find("s.yaml:6: sample.params.rig.bob.mass_kg.uniform: expected a < b"),
            std::string::npos);
  EXPECT_EQ(error_of("seeds: 0\n"), "s.yaml:3: seeds: must be between 1 and 1000000, got 0");
  EXPECT_NE(
      error_of("objective: {minimize: least_squares.width}\n")
          .find("s.yaml:3: objective.minimize: 'least_squares.width' names no results column"),
      std::string::npos);
  EXPECT_NE(error_of("objective: {lower: zeta}\n").find("expected {minimize: METRIC}"),
            std::string::npos);
  const std::string million =
      "seeds: 1000\ngrid:\n  rig.bob.mass_kg: {from: 0.1, to: 1, count: 1001}\n";
  EXPECT_NE(error_of(million).find("1001000 cases (1001 points x 1000 seeds) exceed a million; "
                                   "give --max-cases N"),
            std::string::npos);
  EXPECT_NE(
      error_of("seeds: 3\ngrid:\n  rig.bob.mass_kg: [0.4, 0.5]\n", {std::size_t{5}, std::nullopt})
          .find("6 cases (2 points x 3 seeds) exceed --max-cases 5"),
      std::string::npos);
  // A sweep file changed since its shards ran is named so, not blamed on a --max-cases.
  EXPECT_EQ(error_of("seeds: 3\ngrid:\n  rig.bob.mass_kg: [0.4, 0.5]\n",
                     {std::size_t{4}, std::size_t{4}}),
            "s.yaml: 6 cases, where it had 4 when its shards ran: the sweep file or its base "
            "scene changed since the shards were made");
  EXPECT_NE(error_of("seedz: 3\n").find("s.yaml:3: seedz: unknown key"), std::string::npos);
  EXPECT_NE(error_of("seeds: 3\nseeds: 4\n").find("s.yaml:4: seeds: given twice"),
            std::string::npos);
  EXPECT_NE(
      error_of("grid:\n  rig.bob.mass_kg: [0.4]\n  rig.bob.mass_kg: [0.5]\n").find("given twice"),
      std::string::npos);
  EXPECT_NE(
      error_of("grid:\n  rig.bob.mass_kg: {uniform: [0.4, 0.5]}\n").find("a grid takes a list"),
      std::string::npos);
  EXPECT_NE(error_of("grid:\n  seed: [1, 2]\n").find("the seeds come from 'seeds'"),
            std::string::npos);
  EXPECT_NE(error_of("grid:\n  calibrate.cutof_Hz: [2]\n").find("unknown calibration option"),
            std::string::npos);
  EXPECT_NE(error_of("grid:\n  calibrate.cutoff_Hz: [0]\n")
                .find("s.yaml:4: grid.calibrate.cutoff_Hz: at 0"),
            std::string::npos);
  EXPECT_NE(error_of("grid:\n  rig.bob.mass_kg: [0.4]\nsample:\n  count: 2\n  params:\n"
                     "    rig.bob.mass_kg: {uniform: [0.4, 0.5]}\n")
                .find("also in grid (line 4)"),
            std::string::npos);
  EXPECT_NE(error_of("sample:\n  count: 2\n  levels: 4\n  params: {rig.bob.mass_kg: [0.4]}\n")
                .find("levels is for method: morris only"),
            std::string::npos);
  EXPECT_NE(error_of("sample:\n  method: sobel\n  count: 2\n  params: {rig.bob.mass_kg: [0.4]}\n")
                .find("'sobel' is not one of: lhs, sobol, morris"),
            std::string::npos);
  EXPECT_NE(error_of("grid: {}\n").find("s.yaml:3: grid: is empty"), std::string::npos);
}

TEST(SweepFile, HeaderAndBaseAreChecked) {
  TempDir dir("sweep_file");
  const auto write = [&](const std::string& text) {
    std::ofstream(dir.path() / "h.yaml") << text;
    return scene_error_of([&] { read_sweep_file((dir.path() / "h.yaml").string()); });
  };
  EXPECT_NE(write("base: x.yaml\n").find("sweep: required key is missing"), std::string::npos);
  EXPECT_NE(write("sweep: {name: ../up}\nbase: x.yaml\n").find("sweep.name: '../up'"),
            std::string::npos);
  EXPECT_NE(write("sweep: {name: a}\nbase: nowhere.yaml\n").find(":2: base: no scene file"),
            std::string::npos);
  EXPECT_NE(write("sweep: {name: a}\n").find("base: required key is missing"), std::string::npos);
  EXPECT_NE(write("sweep: {name: a\n").find("YAML syntax error"), std::string::npos);
}

TEST(SweepFile, ReadingHonoursAnInterrupt) {
  // Reading a large sweep (a million values, each key checked on the base scene) takes
  // seconds: SIGTERM, which raises this flag, ends it there.
  const TempDir dir("sweep_file");
  const std::string path = write_sweep(
      dir, "grid:\n  rig.pivot.viscous_Nms_per_rad: {from: 0.001, to: 0.004, count: 3}\n");
  core::request_interrupt();
  EXPECT_THROW(read_sweep_file(path), core::Interrupted);
  core::clear_interrupt();
  EXPECT_EQ(read_sweep_file(path).grid_points(), 3u);
}

}  // namespace
}  // namespace gyrorig::sweep
