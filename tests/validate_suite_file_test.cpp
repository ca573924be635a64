// The suite file reader (validate/src/suite_file.cpp): a good file read to its cases and
// criteria, and each bad one refused with FILE:LINE: key: message before any case runs.
#include "gyrorig/validate/suite_file.hpp"

#include <gtest/gtest.h>

#include "support/scene_error_of.hpp"
#include "sweep_fixtures.hpp"

namespace gyrorig::validate {
namespace {

using testing::scene_error_of;
using testing::TempDir;

// The suite's text with the paper scene's path for SCENE.
std::string with_scene(std::string body) {
  const std::string scene = testing::paper_scene();
  for (auto at = body.find("SCENE"); at != std::string::npos; at = body.find("SCENE")) {
    body.replace(at, 5, scene);
  }
  return body;
}

// The error's message with the suite file's path as "s.yaml".
std::string error_of(const std::string& body) {
  TempDir dir("suite_file");
  const auto path = (dir.path() / "s.yaml").string();
  testing::write_text(path, with_scene(body));
  const std::string e = scene_error_of([&] { read_suite_file(path); });
  const auto at = e.find(path);
  return at == std::string::npos ? e : e.substr(0, at) + "s.yaml" + e.substr(at + path.size());
}

constexpr const char* kHeader = "suite: {name: t}\ncases:\n";

TEST(SuiteFile, ReadsCasesCriteriaAndTheSceneRelativeToTheFile) {
  TempDir dir("suite_file");
  testing::write_text(dir.path() / "scenes" / "a.yaml",
                      testing::read_text(testing::paper_scene("paper_idg500.yaml")));
  const auto path = dir.path() / "suites" / "s.yaml";
  testing::write_text(path,
                      "suite: {name: paper, description: two}\n"
                      "cases:\n"
                      "  - name: inv\n"
                      "    scene: ../scenes/a.yaml\n"
                      "    set: {trial.release_deg: -30, calibrate.bootstrap_replicates: 50}\n"
                      "    seeds: 7\n"
                      "    expect:\n"
                      "      least_squares.scale_err_pct: {abs_max: 0.5, min: -0.4}\n"
                      "      least_squares.covers: {rate_min: 0.9}\n"
                      "      least_squares.nees: {chi2_band: 0.95}\n"
                      "      polarity: inverted\n"
                      "      verdict: out_of_spec\n"
                      "    known_failure: true\n");
  const SuiteSpec s = read_suite_file(path.string());
  EXPECT_EQ(s.name, "paper");
  EXPECT_EQ(s.description, "two");
  ASSERT_EQ(s.cases.size(), 1u);
  const SuiteCase& c = s.cases[0];
  EXPECT_EQ(c.name, "inv");
  EXPECT_TRUE(c.known_failure);
  EXPECT_EQ(std::filesystem::path(c.scene).lexically_normal(),
            (dir.path() / "scenes" / "a.yaml").lexically_normal());
  EXPECT_EQ(c.channel, "idg500_gyro_y");  // the scene's one calibrated gyro
  EXPECT_EQ(c.sweep.seeds, 7u);
  EXPECT_EQ(c.sweep.points(), 1u);
  ASSERT_EQ(c.sweep.grid.size(), 2u);
  EXPECT_EQ(c.sweep.grid[0].key, "trial.release_deg");
  EXPECT_EQ(c.sweep.grid[0].values.values, std::vector<std::string>{"-30"});
  ASSERT_EQ(c.criteria.size(), 6u);
  EXPECT_EQ(c.criteria[0].kind, CriterionKind::kAbsMax);
  EXPECT_EQ(c.criteria[0].limit, 0.5);
  EXPECT_EQ(c.criteria[0].line, 8);
  EXPECT_EQ(c.criteria[1].kind, CriterionKind::kMin);
  EXPECT_EQ(c.criteria[1].limit, -0.4);
  EXPECT_EQ(c.criteria[3].kind, CriterionKind::kNees);
  EXPECT_EQ(c.criteria[3].limit, 0.95);
  EXPECT_EQ(c.criteria[4].expected, "inverted");
  EXPECT_EQ(c.criteria[5].label(), "verdict");
  EXPECT_EQ(c.criteria[2].label(), "least_squares.covers rate_min");
}

TEST(SuiteFile, RefusesAnUnknownMetric) {
  EXPECT_EQ(error_of(std::string(kHeader) + "  - name: a\n    scene: SCENE\n    expect:\n"
                                            "      least_squares.scale_err: {abs_max: 1}\n")
                .substr(0, 64),
            "s.yaml:6: cases[0].expect.least_squares.scale_err: unknown metri");
  // The channel prefix is the case's, not the metric's.
  EXPECT_NE(error_of(std::string(kHeader) + "  - name: a\n    scene: SCENE\n    expect:\n"
                                            "      idg300_gyro_y.zero_bias_err_mV: {abs_max: 1}\n")
                .find("s.yaml:6: cases[0].expect.idg300_gyro_y.zero_bias_err_mV: unknown metric"),
            std::string::npos);
}

TEST(SuiteFile, RefusesAnEncoderMetricOnARigWithoutOne) {
  // A reference named but absent from the recording: exit 2 before any case runs.
  EXPECT_EQ(error_of(std::string(kHeader) + "  - name: a\n    scene: SCENE\n    expect:\n"
                                            "      encoder.least_squares.scale_err_pct: "
                                            "{abs_max: 1}\n"),
            "s.yaml:6: cases[0].expect.encoder.least_squares.scale_err_pct: the scene has no "
            "encoder (sensors.encoder) to calibrate against");
  // So is one over every reference at once: with the pot alone there is nothing to combine.
  EXPECT_EQ(error_of(std::string(kHeader) + "  - name: a\n    scene: SCENE\n    expect:\n"
                                            "      all_references.least_squares.covers: "
                                            "{rate_min: 0.9}\n"),
            "s.yaml:6: cases[0].expect.all_references.least_squares.covers: the scene has no "
            "encoder (sensors.encoder) to calibrate against");
  // The same criterion on the encoder rig reads.
  TempDir dir("suite_file");
  const auto path = (dir.path() / "s.yaml").string();
  testing::write_text(path, std::string(kHeader) + "  - name: a\n    scene: " +
                                testing::paper_scene("paper_idg300_encoder.yaml") +
                                "\n    expect:\n      encoder.least_squares.nees: "
                                "{chi2_band: 0.95}\n");
  const SuiteSpec s = read_suite_file(path);
  ASSERT_EQ(s.cases.size(), 1u);
  EXPECT_TRUE(s.cases[0].sweep.encoder);
  EXPECT_EQ(s.cases[0].criteria.at(0).metric, "encoder.least_squares.nees");
}

TEST(SuiteFile, RefusesAnUnknownCaseKey) {
  const std::string e = error_of(std::string(kHeader) +
                                 "  - name: a\n    scene: SCENE\n    seed: 3\n"
                                 "    expect: {polarity: normal}\n");
  EXPECT_NE(e.find("s.yaml:5: cases[0].seed: unknown key (expected one of: channel, expect,"),
            std::string::npos)
      << e;
}

TEST(SuiteFile, RefusesNoCases) {
  EXPECT_EQ(error_of("suite: {name: t}\ncases: []\n"),
            "s.yaml:2: cases: expected a list of at least one case");
  EXPECT_EQ(error_of("suite: {name: t}\n"),
            "s.yaml:1: cases: required key is missing (a list of cases)");
}

TEST(SuiteFile, RefusesZeroSeeds) {
  EXPECT_EQ(error_of(std::string(kHeader) + "  - name: a\n    scene: SCENE\n    seeds: 0\n"
                                            "    expect: {polarity: normal}\n"),
            "s.yaml:5: cases[0].seeds: must be between 1 and 10000, got 0");
}

TEST(SuiteFile, RefusesDuplicateKeysAndNames) {
  EXPECT_EQ(
      error_of(std::string(kHeader) + "  - name: a\n    scene: SCENE\n    seeds: 2\n    seeds: 3\n"
                                      "    expect: {polarity: normal}\n"),
      "s.yaml:6: cases[0].seeds: given twice in one mapping; keep one");
  EXPECT_EQ(
      error_of(std::string(kHeader) + "  - {name: a, scene: SCENE, expect: {polarity: normal}}\n"
                                      "  - {name: a, scene: SCENE, expect: {polarity: normal}}\n"),
      "s.yaml:4: cases[1].name: 'a' is the name of an earlier case; names must be unique");
}

TEST(SuiteFile, RefusesBadLimitsWordsAndKeys) {
  const std::string head = std::string(kHeader) + "  - name: a\n    scene: SCENE\n";
  EXPECT_EQ(error_of(head + "    expect: {least_squares.covers: {rate_min: 1.5}}\n"),
            "s.yaml:5: cases[0].expect.least_squares.covers.rate_min: must be a share in [0, 1]");
  EXPECT_EQ(error_of(head + "    expect: {least_squares.nees: {abs_max: 1}}\n"),
            "s.yaml:5: cases[0].expect.least_squares.nees.abs_max: unknown key (expected one "
            "of: chi2_band)");
  EXPECT_EQ(error_of(head + "    expect: {polarity: upside_down}\n"),
            "s.yaml:5: cases[0].expect.polarity: 'upside_down' is not one of: normal, inverted, "
            "unknown");
  EXPECT_EQ(error_of(head + "    expect: {}\n"),
            "s.yaml:5: cases[0].expect: is empty: give at least one criterion");
  EXPECT_EQ(error_of(head + "    channel: nope\n    expect: {polarity: normal}\n"),
            "s.yaml:5: cases[0].channel: 'nope' is not a calibrated channel of the scene "
            "(idg300_gyro_y)");
  // A set key the scene refuses names the suite's line and key.
  const std::string e =
      error_of(head + "    set: {rig.bob.mass_kgg: 1}\n    expect: {polarity: normal}\n");
  EXPECT_EQ(e.rfind("s.yaml:5: cases[0].set.rig.bob.mass_kgg: at 1: ", 0), 0u) << e;
}

// A case's name is its seeds' folder, handed to --calibrator as {dir}: the two injections the
// probe found are refused where the suite is read (issue 19).
TEST(SuiteFile, RefusesACaseNameAShellWouldRead) {
  for (const char* name : {"'a;touch X;b'", "'a$(touch X)b'", "'two words'"}) {
    EXPECT_EQ(error_of(std::string(kHeader) + "  - name: " + name +
                       "\n    scene: SCENE\n    expect: {polarity: normal}\n"),
              std::string("s.yaml:3: cases[0].name: '") +
                  std::string(name).substr(1, std::string(name).size() - 2) +
                  "' must hold only the characters A-Z a-z 0-9 . _ - (it names a folder that "
                  "is handed to a shell command)");
  }
}

TEST(SuiteFile, RefusesBoundsNoValueCanPass) {
  const std::string head = std::string(kHeader) + "  - name: a\n    scene: SCENE\n";
  EXPECT_EQ(error_of(head + "    expect: {zeta: {min: 1, max: 0}}\n"),
            "s.yaml:5: cases[0].expect.zeta.max: max 0 contradicts min 1 (line 5): no value "
            "can pass both");
  EXPECT_EQ(error_of(head + "    expect:\n      zero_bias_err_mV:\n        abs_max: 2\n"
                            "        min: 3\n"),
            "s.yaml:8: cases[0].expect.zero_bias_err_mV.min: min 3 contradicts abs_max 2 "
            "(line 7): no value can pass both");
  EXPECT_EQ(error_of(head + "    expect: {zeta: {max: -3, abs_max: 2}}\n"),
            "s.yaml:5: cases[0].expect.zeta.abs_max: abs_max 2 contradicts max -3 (line 5): no "
            "value can pass both");
  EXPECT_EQ(error_of(head + "    expect: {zeta: {min: .nan}}\n"),
            "s.yaml:5: cases[0].expect.zeta.min: must be a finite number, got '.nan'");
  // Bounds that meet still leave one value that passes.
  TempDir dir("suite_file");
  const auto path = (dir.path() / "s.yaml").string();
  testing::write_text(path, with_scene(head + "    expect: {zeta: {min: 0.5, max: 0.5}}\n"));
  EXPECT_EQ(read_suite_file(path).cases.at(0).criteria.size(), 2u);
}

}  // namespace
}  // namespace gyrorig::validate
