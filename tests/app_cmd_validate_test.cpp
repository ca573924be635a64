// gyrorig validate as a user runs it: exit 0 on the shipped paper suite, 0 on the shipped
// stress suite with each known failure reported as expected, 1 on a suite with a case built to
// fail (its JUnit file parses and names the failing criterion), 0 when the failing case is a
// known failure, and 2 on each bad suite file with FILE:LINE: key, before anything is written.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "gyrorig/renders_gl/png.hpp"
#include "support/chromium.hpp"
#include "support/junit_parse.hpp"
#include "support/run_gyrorig.hpp"
#include "sweep_fixtures.hpp"

namespace gyrorig {
namespace {

using testing::read_text;
using testing::run_gyrorig;
using testing::TempDir;

std::string shipped_suite(const std::string& name) {
  return (std::filesystem::path(testing::paper_scene()).parent_path() / "suites" / name).string();
}

// A suite of one short case (20 s of swing, 50 bootstrap replicates, 3 seeds) of the IDG-300.
std::string write_suite(const TempDir& dir, const std::string& expect, bool known_failure) {
  const auto path = dir.path() / "s.yaml";
  testing::write_text(
      path, "suite: {name: t}\ncases:\n  - name: built\n    scene: " + testing::paper_scene() +
                "\n    set: {trial.max_duration_s: 20, "
                "calibrate.bootstrap_replicates: 50}\n    seeds: 3\n"
                "    known_failure: " +
                (known_failure ? "true" : "false") + "\n    expect:\n" + expect);
  return path.string();
}

TEST(ValidateCommand, ThePaperSuitePasses) {
  TempDir dir("validate_cmd");
  const auto out = dir.path() / "out", junit = dir.path() / "j.xml";
  const auto r = run_gyrorig("validate " + shipped_suite("paper.yaml") + " --out " + out.string() +
                             " --junit " + junit.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  // Both boards in both of the paper's planes (YR and XR): 4 cases, 7 + 9 + 7 + 7 criteria.
  EXPECT_NE(r.out.find("suite paper: 4 cases, 0 failed"), std::string::npos) << r.out;
  const std::string parsed = testing::junit_summary(junit);
  EXPECT_EQ(parsed.substr(0, parsed.find('\n')), "30 0 0") << parsed;
  EXPECT_NE(parsed.find("paper.idg500_inverted|polarity||\n"), std::string::npos) << parsed;
  EXPECT_NE(parsed.find("paper.idg500_xr_in_spec|polarity||\n"), std::string::npos) << parsed;
  EXPECT_EQ(read_text(junit).substr(0, 200), read_text(out / "junit.xml").substr(0, 200));
  for (const char* f : {"report.html", "criteria.csv", "manifest.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  EXPECT_NE(read_text(out / "report.html").find("idg500_inverted: pass"), std::string::npos);
  EXPECT_NE(read_text(out / "report.html").find("idg300_xr_in_spec: pass"), std::string::npos);
  // A figure per case, embedded in the page: the intervals drawn in least squares' blue and
  // the histogram mode's red (20 bars each, a few hundred pixels at least).
  const std::string page = read_text(out / "report.html");
  for (int k = 1; k <= 4; ++k) {
    const auto fig = out / ("fig_case_0" + std::to_string(k) + ".png");
    ASSERT_TRUE(std::filesystem::exists(fig)) << fig;
    const auto png = renders::read_png(fig);
    EXPECT_GT(testing::pixels_of(png, 31, 119, 180), 300u) << fig;
    EXPECT_GT(testing::pixels_of(png, 214, 39, 40), 300u) << fig;
    EXPECT_NE(page.find(fig.filename().string() + ": each seed"), std::string::npos) << fig;
  }
}

// The stress suite's expected outcomes, failures included: every case passes but the known
// failures, each of which (`<case>_known_failure`, holding only the criteria expected to fail)
// fails every criterion it holds, and none passes unexpectedly. The counts follow the suite:
// update them with it (scripts/measure_suite.py scenes/suites/stress.yaml).
TEST(ValidateCommand, TheStressSuiteGivesItsExpectedOutcomes) {
  TempDir dir("validate_cmd");
  const auto junit = dir.path() / "j.xml";
  const auto r =
      run_gyrorig("validate " + shipped_suite("stress.yaml") + " --junit " + junit.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  // 15 cases and 6 known failures: clock drift, the default's line slope, intervals too wide.
  EXPECT_NE(r.out.find("suite stress: 21 cases, 0 failed, 6 expected failures, "
                       "0 unexpected passes"),
            std::string::npos)
      << r.out;
  const std::string parsed = testing::junit_summary(junit);
  EXPECT_EQ(parsed.substr(0, parsed.find('\n')), "182 0 15") << parsed;
  std::istringstream lines(parsed.substr(parsed.find('\n') + 1));
  for (std::string line; std::getline(lines, line);) {
    const bool known = line.find("_known_failure|") != std::string::npos;
    EXPECT_TRUE(line.ends_with(known ? "||skipped" : "||")) << line;
  }
  // The clock drift: every seed's Kc low (checked), no interval covering the truth (expected).
  EXPECT_NE(parsed.find("stress.clock_drift_1e4ppm|least_squares.scale_err_pct max||\n"),
            std::string::npos)
      << parsed;
  EXPECT_NE(parsed.find("stress.clock_drift_1e4ppm_known_failure|least_squares.covers "
                        "rate_min||skipped\n"),
            std::string::npos)
      << parsed;
  // The filter and saturation cases' intervals cover the DC scale (issue 11).
  for (const char* c : {"gyro_filter_10hz_first_order", "saturated_100dps"}) {
    EXPECT_NE(parsed.find("stress." + std::string(c) + "|least_squares.covers rate_min||\n"),
              std::string::npos)
        << c << parsed;
  }
}

TEST(ValidateCommand, ACaseBuiltToFailExits1AndJunitNamesTheCriterion) {
  TempDir dir("validate_cmd");
  // The IDG-300 is in spec with normal polarity: the verdict criterion must fail.
  const std::string file = write_suite(dir, "      polarity: normal\n      verdict: out_of_spec\n",
                                       /*known_failure=*/false);
  const auto junit = dir.path() / "j.xml";
  const auto r = run_gyrorig("validate " + file + " --junit " + junit.string());
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("suite t: 1 of 1 cases failed"), std::string::npos) << r.err;
  EXPECT_EQ(testing::junit_summary(junit),
            "2 1 0\n"
            "t.built|polarity||\n"
            "t.built|verdict|measured 0/3 out_of_spec, limit every seed out_of_spec|\n");
}

TEST(ValidateCommand, AKnownFailureFailingIsNoFailureOfTheSuite) {
  TempDir dir("validate_cmd");
  const std::string file = write_suite(dir, "      verdict: out_of_spec\n", /*known_failure=*/true);
  const auto junit = dir.path() / "j.xml";
  const auto r = run_gyrorig("validate " + file + " --junit " + junit.string());
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("fail (expected)"), std::string::npos) << r.out;
  EXPECT_EQ(testing::junit_summary(junit), "1 0 1\nt.built|verdict||skipped\n");
}

TEST(ValidateCommand, BadSuiteFilesExit2AndWriteNothing) {
  const std::string head =
      "suite: {name: t}\ncases:\n  - name: a\n    scene: " + testing::paper_scene() + "\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {head + "    expect: {least_squares.nothing: {max: 1}}\n",
       ":5: cases[0].expect.least_squares.nothing: unknown metric"},
      {head + "    expext: {polarity: normal}\n", ":5: cases[0].expext: unknown key"},
      {"suite: {name: t}\ncases: []\n", ":2: cases: expected a list of at least one case"},
      {head + "    seeds: 0\n    expect: {polarity: normal}\n",
       ":5: cases[0].seeds: must be between 1 and 10000, got 0"},
  };
  for (const auto& [body, message] : bad) {
    TempDir dir("validate_cmd");
    const auto file = dir.path() / "s.yaml";
    testing::write_text(file, body);
    const auto out = dir.path() / "out", junit = dir.path() / "j.xml";
    const auto r = run_gyrorig("validate " + file.string() + " --out " + out.string() +
                               " --junit " + junit.string());
    EXPECT_EQ(r.status, 2) << body;
    EXPECT_NE(r.err.find(file.string() + message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << body;
    EXPECT_FALSE(std::filesystem::exists(junit)) << body;
  }
}

}  // namespace
}  // namespace gyrorig

namespace gyrorig {
namespace {

// Issue 20's references suite: the zero-rate Kc honest with every static reference and against
// the encoder (one read head and two), the default's line slope failing coverage and NEES with each
// protractor and against the encoder (its four known failures), and nothing passing unexpectedly.
// The counts follow the suite: update them with it (scripts/measure_suite.py
// scenes/suites/references.yaml).
TEST(ValidateCommand, TheReferencesSuiteGivesItsExpectedOutcomes) {
  TempDir dir("validate_cmd");
  const auto out = dir.path() / "out";
  const auto r =
      run_gyrorig("validate " + shipped_suite("references.yaml") + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("suite references: 14 cases, 0 failed, 4 expected failures, "
                       "0 unexpected passes"),
            std::string::npos)
      << r.out;
  // The encoder case (the 11th) is also judged over both references at once: its figure adds
  // that method's intervals in green; a pot-only case's has none.
  const auto green = [&](const char* name) {
    return testing::pixels_of(renders::read_png(out / name), 44, 160, 44);
  };
  EXPECT_GT(green("fig_case_11.png"), 300u);
  EXPECT_EQ(green("fig_case_01.png"), 0u);
}

// A gyro saturating at 100 deg/s (the swing peaks near 190): before clipped samples were left
// out, least squares gave 1.618 mV/(deg/s) against the true 1.90 with no warning. The
// interval's honesty is judged by the mean NEES in its chi-square band over the 2 seeds: an
// honest 95 % interval misses one of two seeds 1 time in 10, and seed 1 does (error 0.68 %,
// NEES 3.95) since the truth is the scale at the swing's temperature, while the 15 % error of
// the clipped fit would put the NEES in the hundreds.
TEST(ValidateCommand, ASaturatedGyroIsCalibratedOnItsUnclippedSwing) {
  TempDir dir("validate_cmd");
  const auto path = dir.path() / "s.yaml";
  testing::write_text(
      path, "suite: {name: t}\ncases:\n  - name: sat\n    scene: " + testing::paper_scene() +
                "\n    set: {sensors.board.gyro.axes.y.saturation_dps: 100}\n"
                "    seeds: 2\n    expect:\n"
                "      least_squares.scale_err_pct: {abs_max: 1.0}\n"
                "      integrated.scale_err_pct: {abs_max: 1.0}\n"
                "      least_squares.nees: {chi2_band: 0.95}\n"
                "      verdict: in_spec\n");
  const auto r = run_gyrorig("validate " + path.string());
  EXPECT_EQ(r.status, 0) << r.out << r.err;
}

}  // namespace
}  // namespace gyrorig
