// gyrorig run, the README's main job: both paper boards end to end, and the comparison it
// prints and writes is the calibration's, next to the truth the simulation knows.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/run_gyrorig.hpp"

namespace gyrorig {
namespace {

using testing::read_text;
using testing::run_gyrorig;
using testing::TempDir;

TEST(Run, BothPaperBoardsGiveThePapersTable1) {
  TempDir dir("run");
  // 30 s of swing is plenty for the estimates and keeps the suite quick.
  const auto r =
      run_gyrorig("run --out " + dir.str() + " --no-frames --set trial.max_duration_s=30");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Table 1 of the paper against gyrorig"), std::string::npos) << r.out;
  const auto summary = nlohmann::json::parse(read_text(dir.path() / "summary.json"));
  ASSERT_EQ(summary["rows"].size(), 2u);
  for (const auto& row : summary["rows"]) {
    const std::string part = row["part"];
    const double ls = row["least_squares_V_per_dps"];
    const double truth = row["truth_V_per_dps"];
    const double calibration = nlohmann::json::parse(
        read_text(dir.path() / row["scene"].get<std::string>() /
                  "calibration.json"))["gyros"][row["channel"].get<std::string>()]
                                      ["scale_V_per_dps"]["least_squares"]["value"];
    // The table is the calibration's own number, not a recomputation.
    EXPECT_EQ(ls, calibration);
    // Issue 4's accuracy bound for least squares against the as-built truth.
    EXPECT_NEAR(ls, truth, 0.005 * std::abs(truth)) << part;
    EXPECT_TRUE(row["truth_inside_ci95"].get<bool>()) << part;
    // Inside, and not by being wide: the half-width is 0.50 % (IDG-300) and 0.51 % (IDG-500)
    // of |Kc| for this 30 s swing; 0.8 % is half again, so an SE grown by half fails.
    const double lo = row["least_squares_ci95"][0], hi = row["least_squares_ci95"][1];
    EXPECT_LT(0.5 * (hi - lo), 0.008 * std::abs(truth)) << part;
    if (part == "IDG-300") {
      EXPECT_EQ(row["polarity"], "normal");
      EXPECT_EQ(row["verdict"], "in_spec");
      EXPECT_NEAR(ls, 0.0019, 0.00005);  // the paper's 0.0019, to its printed precision
    } else {
      EXPECT_EQ(part, "IDG-500");
      EXPECT_EQ(row["polarity"], "inverted");
      EXPECT_EQ(row["verdict"], "out_of_spec");
      EXPECT_NEAR(ls, -0.00083, 0.000005);  // the paper's 0.00083 (printed precision), inverted
    }
  }
  for (const char* f : {"paper_idg300/calibration.json", "paper_idg500/calibration.json",
                        "paper_idg300/truth.json", "paper_idg500/recording.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  }
}

TEST(Run, ValidatesEverySceneBeforeWritingAnything) {
  TempDir dir("run_bad");
  const auto out = dir.path() / "out";
  const auto r = run_gyrorig("run --out " + out.string() + " --set rig.bob.mass_kg=-1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("rig.bob.mass_kg"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace gyrorig
