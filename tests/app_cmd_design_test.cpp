// `gyrorig design` as a user runs it: the published folder, the same bytes on one or two
// threads, and each bad input refused with exit status 2, its file, line and key, and nothing
// written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "design_fixtures.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig {
namespace {

namespace fs = std::filesystem;
using testing::quick_design;
using testing::TempDir;

// The design file at DIR/d.yaml, its base the paper scene by its full path.
std::string write_design(const TempDir& dir, std::string text) {
  const std::string base = (testing::design_scenes_dir() / "paper_idg300.yaml").string();
  text.replace(text.find("paper_idg300.yaml"), 17, base);
  const auto path = dir.path() / "d.yaml";
  std::ofstream(path) << text;
  return path.string();
}

TEST(AppDesign, PublishesTheFolderAndTheSameBytesOnOneOrTwoThreads) {
  TempDir dir("design");
  const std::string file = write_design(dir, quick_design());
  const auto one = testing::run_gyrorig("design " + file + " --out " + (dir.path() / "a").string() +
                                        " --threads 1");
  ASSERT_EQ(one.status, 0) << one.err;
  const auto two = testing::run_gyrorig("design " + file + " --out " + (dir.path() / "b").string() +
                                        " --threads 2 --no-figures");
  ASSERT_EQ(two.status, 0) << two.err;
  for (const char* f :
       {"design.json", "design.csv", "manifest.json", "report.html", "fig_design_profiles.png"}) {
    EXPECT_TRUE(fs::exists(dir.path() / "a" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "b" / "report.html"));
  for (const char* f : {"design.json", "design.csv"}) {
    EXPECT_EQ(testing::read_text(dir.path() / "a" / f), testing::read_text(dir.path() / "b" / f))
        << f;
  }
  const auto j = nlohmann::json::parse(testing::read_text(dir.path() / "a" / "design.json"));
  EXPECT_EQ(j["optimum"]["variables"]["sensors.pot_static.trials"], "12");
  EXPECT_EQ(j["confirmed"].size(), 2u);
  EXPECT_NE(one.out.find("optimum: predicted"), std::string::npos) << one.out;
}

// Each bad file: exit status 2, one line naming the file, line and key, no folder.
void expect_refused(const std::string& text, const std::string& where) {
  TempDir dir("design_bad");
  const std::string file = write_design(dir, text);
  const fs::path out = dir.path() / "out";
  const auto r = testing::run_gyrorig("design " + file + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(file + ":" + where), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(AppDesign, RefusesBadInputWithStatus2AndWritesNothing) {
  std::string empty = quick_design();
  empty.replace(empty.find("max: 12"), 7, "max: 3");
  expect_refused(empty, "7: variables.sensors.pot_static.trials: the bounds are empty");
  std::string range = quick_design();
  range.replace(range.find("min: 3"), 6, "min: 0");
  expect_refused(range, "7: variables.sensors.pot_static.trials: at 0:");
  expect_refused(quick_design("constraints:\n  swing_minutes: {max: 2}\n"),
                 "9: constraints.swing_minutes: 'swing_minutes' names nothing the model computes");
  std::string algorithm = quick_design();
  algorithm.replace(algorithm.find("GN_DIRECT_L"), 11, "GN_NOT_THERE");
  expect_refused(algorithm,
                 "10: search.global.algorithm: 'GN_NOT_THERE' is not an NLopt algorithm");
  expect_refused(quick_design("constraints:\n  time_on_rig_s: {max: 60}\n"),
                 "9: constraints.time_on_rig_s: no feasible design");
}

}  // namespace
}  // namespace gyrorig
