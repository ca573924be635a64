// gyrorig sweep as a user runs it: a bad sweep file exits 2 with FILE:LINE: key and writes
// nothing; 1 and 2 threads write the same bytes; --case N writes a trial folder that
// `gyrorig simulate` and `gyrorig calibrate` repeat to the last digit; sobol samples write
// sensitivity indices; a design point that fails in every case is a failed row with the
// figures on as with them off; a key of a million values is checked in seconds, not hours.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_gyrorig.hpp"
#include "sweep_fixtures.hpp"

namespace gyrorig {
namespace {

using testing::read_text;
using testing::run_gyrorig;
using testing::TempDir;
using testing::write_sweep;

TEST(SweepCommand, BadSweepFilesExit2AndWriteNothing) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"grid:\n  rig.bob.massx_kg: [1]\n", ":4: grid.rig.bob.massx_kg: at 1: "},
      {"grid:\n  rig.bob.mass_kg: []\n", ":4: grid.rig.bob.mass_kg: the list of values is empty"},
      {"grid:\n  trial.release_deg: {from: -20, to: -60, count: 0}\n",
       ":4: grid.trial.release_deg.count: must be between 1"},
      {"grid:\n  trial.release_deg: {from: -20, to: -20, count: 2}\n",
       ":4: grid.trial.release_deg: from equals to"},
      {"sample:\n  count: 3\n  params:\n    rig.bob.mass_kg: {log_uniform: [0, 1]}\n",
       ":6: sample.params.rig.bob.mass_kg.log_uniform: log_uniform needs 0 < a < b"},
      {"sample:\n  count: 3\n  params:\n    rig.bob.mass_kg: {normal: [0.5, 0]}\n",
       ":6: sample.params.rig.bob.mass_kg.normal: the standard deviation must be > 0"},
      {"seeds: 0\n", ":3: seeds: must be between 1"},
      {"seeds: {count: 2, common: often}\n", ":3: seeds.common: expected true or false"},
      {"seeds: {common: true}\n", ":3: seeds.count: required key is missing"},
      {"objective: {minimize: least_squares.nothing}\n", ":3: objective.minimize: "},
      {"seeds: 1000\ngrid:\n  rig.bob.mass_kg: {from: 0.1, to: 1, count: 1001}\n",
       ": 1001000 cases (1001 points x 1000 seeds) exceed a million; give --max-cases N"},
  };
  for (const auto& [body, message] : bad) {
    TempDir dir("sweep_cmd");
    const std::string file = write_sweep(dir, body);
    const auto out = dir.path() / "out";
    const auto r = run_gyrorig("sweep " + file + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << body;
    EXPECT_NE(r.err.find(file + message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << body;
  }
}

TEST(SweepCommand, ThreadsChangeNoByteAndCaseReplaysExactly) {
  TempDir dir("sweep_cmd");
  const std::string file = write_sweep(dir, testing::kSmallSweep);
  const auto one = dir.path() / "one", two = dir.path() / "two", case1 = dir.path() / "case1";
  const auto r1 = run_gyrorig("sweep " + file + " --out " + one.string() + " --threads 1");
  ASSERT_EQ(r1.status, 0) << r1.err;
  const auto r2 = run_gyrorig("sweep " + file + " --out " + two.string() + " --threads 2");
  ASSERT_EQ(r2.status, 0) << r2.err;
  EXPECT_NE(r2.out.find("best point "), std::string::npos) << r2.out;
  // Whether the best stands out, in the terminal and in the report.
  EXPECT_NE(r2.out.find("distinguishable from the other point: the 95 % interval"),
            std::string::npos)
      << r2.out;
  EXPECT_NE(read_text(two / "report.html").find("distinguishable from the other point"),
            std::string::npos);
  for (const char* f : {"results.csv", "summary.csv"}) {
    EXPECT_EQ(read_text(one / f), read_text(two / f)) << f;
  }
  // The results row of case 1, and its least-squares Kc.
  std::stringstream csv(read_text(one / "results.csv"));
  std::string header, row;
  std::getline(csv, header);
  for (int k = 0; k <= 1; ++k) std::getline(csv, row);
  const auto field = [](const std::string& line, std::size_t i) {
    std::stringstream ss(line);
    std::string f;
    for (std::size_t k = 0; k <= i; ++k) std::getline(ss, f, ',');
    return f;
  };
  std::size_t ls = 0;
  while (field(header, ls) != "idg300_gyro_y.least_squares.scale_V_per_dps") ++ls;
  const double kc = std::stod(field(row, ls));

  // --case 1 alone: the same row, a full trial folder.
  const auto rc = run_gyrorig("sweep " + file + " --case 1 --no-figures --out " + case1.string());
  ASSERT_EQ(rc.status, 0) << rc.err;
  EXPECT_NE(rc.out.find(row + "\n"), std::string::npos) << rc.out;
  for (const char* f : {"recording.csv", "truth.json", "scene.yaml", "calibration.json"}) {
    EXPECT_TRUE(std::filesystem::exists(case1 / f)) << f;
  }
  const double case_kc = nlohmann::json::parse(read_text(
      case1 /
      "calibration.json"))["gyros"]["idg300_gyro_y"]["scale_V_per_dps"]["least_squares"]["value"];
  EXPECT_EQ(case_kc, kc);

  // And by hand, as two processes: simulate the folder's scene.yaml, calibrate with the
  // case's calibration seed (printed by --case).
  const auto seed_at = rc.out.find("calibration seed ");
  ASSERT_NE(seed_at, std::string::npos);
  const std::string cal_seed =
      rc.out.substr(seed_at + 17, rc.out.find(' ', seed_at + 17) - seed_at - 17);
  const auto hand = dir.path() / "hand";
  ASSERT_EQ(run_gyrorig("simulate " + (case1 / "scene.yaml").string() + " --no-figures --out " +
                        hand.string())
                .status,
            0);
  const auto rcal = run_gyrorig("calibrate " + hand.string() +
                                " --no-figures -q --bootstrap 50 --seed " + cal_seed);
  ASSERT_EQ(rcal.status, 0) << rcal.err;
  const double hand_kc = nlohmann::json::parse(read_text(
      hand /
      "calibration.json"))["gyros"]["idg300_gyro_y"]["scale_V_per_dps"]["least_squares"]["value"];
  EXPECT_EQ(hand_kc, kc);

  const auto bad = run_gyrorig("sweep " + file + " --case 4 --out " + (dir.path() / "x").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--case 4: the sweep has 4 cases (0 ... 3)"), std::string::npos);
}

TEST(SweepCommand, SobolSampleWritesSensitivityIndices) {
  TempDir dir("sweep_cmd");
  // Calibration options only: one physics and recording for every case.
  const std::string file = write_sweep(dir,
                                       "grid:\n"
                                       "  trial.max_duration_s: [20]\n"
                                       "sample:\n"
                                       "  method: sobol\n"
                                       "  count: 4\n"
                                       "  params:\n"
                                       "    calibrate.cutoff_Hz: {uniform: [2, 6]}\n"
                                       "    calibrate.bootstrap_replicates: [20, 40]\n"
                                       "objective: {minimize: least_squares.ci95_width_pct}\n");
  const auto out = dir.path() / "out";
  const auto r = run_gyrorig("sweep " + file + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("16 cases (16 design points x 1 seeds), 0 failed, 1 rig simulations"),
            std::string::npos)
      << r.out;
  const std::string s = read_text(out / "sensitivity.csv");
  EXPECT_EQ(s.substr(0, s.find('\n')),
            "trial.max_duration_s,metric,parameter,S1,S1_lo,S1_hi,ST,ST_lo,ST_hi");
  EXPECT_NE(s.find("20,idg300_gyro_y.least_squares.ci95_width_pct,calibrate.cutoff_Hz,"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find(",calibrate.bootstrap_replicates,"), std::string::npos);
}

TEST(SweepCommand, FailedPointsAreRowsWithTheFiguresOnAsOff) {
  TempDir dir("sweep_cmd");
  // The normal's mean passes the check; LHS puts one point of four in its lowest quarter,
  // where every draw is a negative damping the scene refuses.
  const std::string file =
      write_sweep(dir,
                  "grid:\n"
                  "  trial.max_duration_s: [20]\n"
                  "  calibrate.bootstrap_replicates: [50]\n"
                  "sample:\n"
                  "  count: 4\n"
                  "  params:\n"
                  "    rig.pivot.viscous_Nms_per_rad: {normal: [0.002, 0.004]}\n");
  const auto figures = dir.path() / "figures", none = dir.path() / "none";
  const auto a = run_gyrorig("sweep " + file + " --out " + figures.string());
  const auto b = run_gyrorig("sweep " + file + " --no-figures --out " + none.string());
  ASSERT_EQ(b.status, 0) << b.err;
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.out.find("4 of 4 cases (4 design points x 1 seeds), 1 failed"), std::string::npos)
      << a.out;
  EXPECT_EQ(read_text(figures / "results.csv"), read_text(none / "results.csv"));
  const std::string html = read_text(figures / "report.html");
  EXPECT_NE(html.find("<figcaption>worst: point"), std::string::npos);
  EXPECT_NE(html.find("the points ranked below it failed in every case"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(figures / "manifest.json"));
}

TEST(SweepCommand, ASampledRangeOutsideTheKeysIsRefusedBeforeAnyCase) {
  TempDir dir("sweep_cmd");
  const std::string file =
      write_sweep(dir,
                  "sample:\n  count: 4\n  params:\n"
                  "    rig.pivot.viscous_Nms_per_rad: {uniform: [-0.01, 0.03]}\n");
  const auto out = dir.path() / "out";
  const auto r = run_gyrorig("sweep " + file + " --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(file + ":6: sample.params.rig.pivot.viscous_Nms_per_rad: at -0.01: "),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(SweepCommand, AMillionValueGridIsCheckedOncePerKey) {
  TempDir dir("sweep_cmd");
  // At 2 to 6 ms a value on the base scene, checking each value took an hour or more.
  const std::string file =
      write_sweep(dir,
                  "grid:\n  trial.max_duration_s: [20]\n  calibrate.bootstrap_replicates: [50]\n"
                  "  rig.pivot.viscous_Nms_per_rad: {from: 0.001, to: 0.004, count: 1000000}\n");
  const auto out = dir.path() / "out";
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_gyrorig("sweep " + file + " --case 999999 --no-figures --out " + out.string());
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("case 999999 (point 999999, seed 0)"), std::string::npos) << r.out;
  EXPECT_LT(took_s, 120.0);
  // A value in a range that the scene refuses is still found, at the range's end.
  const std::string bad = write_sweep(
      dir, "grid:\n  rig.pivot.viscous_Nms_per_rad: {from: 0.004, to: -0.001, count: 1000000}\n",
      "bad.yaml");
  const auto rb = run_gyrorig("sweep " + bad + " --case 0 --out " + (dir.path() / "b").string());
  EXPECT_EQ(rb.status, 2);
  EXPECT_NE(rb.err.find(":4: grid.rig.pivot.viscous_Nms_per_rad: at -0.001: "), std::string::npos)
      << rb.err;
}

}  // namespace
}  // namespace gyrorig
