// `gyrorig design` as a user runs it: the published folder, the same bytes on one or two
// threads, and each bad input refused with exit status 2, its file, line and key, and nothing
// written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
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

// The design into DIR/a on one thread, then DIR/b on two with `second_args`; the first run's
// result, or the second's when it failed.
testing::CommandResult run_twice(const TempDir& dir, const std::string& text,
                                 const std::string& second_args = "") {
  const std::string file = write_design(dir, text);
  const auto one = testing::run_gyrorig("design " + file + " --out " + (dir.path() / "a").string() +
                                        " --threads 1");
  const auto two = testing::run_gyrorig("design " + file + " --out " + (dir.path() / "b").string() +
                                        " --threads 2" + second_args);
  return one.status != 0 ? one : two.status != 0 ? two : one;
}

TEST(AppDesign, PublishesTheFolderAndTheSameBytesOnOneOrTwoThreads) {
  TempDir dir("design");
  const auto one = run_twice(dir, quick_design(), " --no-figures");
  ASSERT_EQ(one.status, 0) << one.err;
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

// Five variables: four profiles on the first page and the fifth on a second one (before, the
// fifth variable's profile was drawn nowhere).
TEST(AppDesign, EveryVariablesProfileIsDrawnFourToAPage) {
  TempDir dir("design_pages");
  std::string text = quick_design("", "confirm: {top: 1, seeds: 2}\n");
  const std::string vars = "variables:\n";
  text.replace(text.find(vars), vars.size(),
               vars +
                   "  calibrate.zero_rate_scale: {choices: [false, true]}\n"
                   "  calibrate.min_rate_dps: {choices: [15, 20]}\n"
                   "  calibrate.cutoff_Hz: {choices: [3, 4]}\n"
                   "  calibrate.clock_tolerance_ppm: {choices: [20, 50]}\n");
  const auto r = testing::run_gyrorig("design " + write_design(dir, text) + " --out " +
                                      (dir.path() / "a").string() + " --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"fig_design_profiles.png", "fig_design_profiles_2.png"})
    EXPECT_TRUE(fs::exists(dir.path() / "a" / f)) << f;
  EXPECT_FALSE(fs::exists(dir.path() / "a" / "fig_design_profiles_3.png"));
  EXPECT_NE(testing::read_text(dir.path() / "a" / "report.html").find("fig_design_profiles_2.png"),
            std::string::npos);
}

std::string pareto_design() { return testing::quick_front_design(3); }

// A CSV line's fields (a quoted field may hold commas; design.csv quotes only the reason).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

TEST(AppDesign, TheFrontIsTheNonDominatedRowsSortedAndTheSameOnOneOrTwoThreads) {
  TempDir dir("design_front");
  ASSERT_EQ(run_twice(dir, pareto_design()).status, 0);
  for (const char* f : {"design.json", "design.csv", "fig_design_pareto.png"}) {
    EXPECT_EQ(testing::read_text(dir.path() / "a" / f), testing::read_text(dir.path() / "b" / f))
        << f;
  }
  // Non-domination computed here from design.csv alone, over its feasible rows but the base's.
  std::istringstream csv(testing::read_text(dir.path() / "a" / "design.csv"));
  std::string line;
  std::getline(csv, line);
  const auto header = csv_fields(line);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t phase = col("phase"), feasible = col("feasible"), mark = col("pareto_front"),
                    u = col("combined_uncertainty_pct"), t = col("time_on_rig_s");
  ASSERT_LT(mark, header.size());
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(csv_fields(line));
  const auto candidate = [&](const std::vector<std::string>& r) {
    return r[phase] != "base" && r[feasible] == "1";
  };
  std::size_t marked = 0;
  for (const auto& r : rows) {
    bool dominated = false;
    for (const auto& o : rows) {
      if (!candidate(r) || !candidate(o)) continue;
      const double ur = std::stod(r[u]), tr = std::stod(r[t]);
      const double uo = std::stod(o[u]), to = std::stod(o[t]);
      dominated = dominated || (uo <= ur && to <= tr && (uo < ur || to < tr));
    }
    const bool on = candidate(r) && !dominated;
    EXPECT_EQ(r[mark], on ? "1" : "0") << "row " << r[0];
    marked += on;
  }
  EXPECT_GT(marked, 2u);
  // design.json's front: sorted by the first objective, so falling in the second.
  const auto j = nlohmann::json::parse(testing::read_text(dir.path() / "a" / "design.json"));
  const auto& front = j["pareto_front"];
  ASSERT_GE(front.size(), 3u);
  for (std::size_t k = 1; k < front.size(); ++k) {
    EXPECT_LT(front[k - 1]["objectives"]["combined_uncertainty_pct"].get<double>(),
              front[k]["objectives"]["combined_uncertainty_pct"].get<double>());
    EXPECT_GT(front[k - 1]["objectives"]["time_on_rig_s"].get<double>(),
              front[k]["objectives"]["time_on_rig_s"].get<double>());
  }
  EXPECT_EQ(j["objective"]["minimize"][1], "time_on_rig_s");
  EXPECT_EQ(j["optimum"]["variables"], front[0]["variables"]);
  EXPECT_NE(testing::read_text(dir.path() / "a" / "report.html").find("fig_design_pareto.png"),
            std::string::npos);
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

TEST(AppDesign, RefusesAFrontOfThreeOfAnUnknownNameOrOfOneNameTwice) {
  const auto with = [](const std::string& minimize) {
    std::string text = pareto_design();
    text.replace(text.find("[combined_uncertainty_pct, time_on_rig_s]"), 41, minimize);
    return text;
  };
  expect_refused(with("[combined_uncertainty_pct, time_on_rig_s, swing_s]"),
                 "8: objective.minimize: a front takes two objectives, not 3");
  expect_refused(with("[combined_uncertainty_pct, hours]"),
                 "8: objective.minimize: 'hours' names nothing the model computes");
  expect_refused(with("[time_on_rig_s, time_on_rig_s]"),
                 "8: objective.minimize: 'time_on_rig_s' is named twice");
}

}  // namespace
}  // namespace gyrorig
