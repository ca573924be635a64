// gyrorig validate --calibrator: a lab's calibrator in Python (least squares with numpy, from
// Debian's python3-numpy) judged like the built-in calibration gives the same pass/fail table;
// one that writes garbage, hangs or crashes gives failed cases with their reasons.
#include <gtest/gtest.h>

#include <sstream>
#include <tuple>

#include "support/run_gyrorig.hpp"
#include "sweep_fixtures.hpp"

namespace gyrorig {
namespace {

using testing::read_text;
using testing::run_gyrorig;
using testing::TempDir;

std::string calibrator(const std::string& file) {
  return std::string(GYRORIG_TEST_DATA_DIR) + "/calibrators/" + file;
}

// Both boards, 2 seeds of a 30 s swing; one criterion tight enough that both fail it.
std::string write_suite(const TempDir& dir) {
  std::string body = "suite: {name: ext}\ncases:\n";
  for (const auto& [board, polarity, verdict] : {std::tuple{"idg300", "normal", "in_spec"},
                                                 std::tuple{"idg500", "inverted", "out_of_spec"}}) {
    body += std::string("  - name: ") + board +
            "\n    scene: " + testing::paper_scene(std::string("paper_") + board + ".yaml") +
            "\n    set: {trial.max_duration_s: 30, calibrate.bootstrap_replicates: 50}\n"
            "    seeds: 2\n    expect:\n"
            "      least_squares.scale_err_pct: {abs_max: 1.0}\n"
            "      least_squares.scale_V_per_dps: {max: 0}\n"
            "      zero_bias_err_mV: {abs_max: 0.5}\n"
            "      polarity: " +
            polarity + "\n      verdict: " + verdict + "\n";
  }
  testing::write_text(dir.path() / "s.yaml", body);
  return (dir.path() / "s.yaml").string();
}

// criteria.csv without the measured values and details: case, criterion, pass.
std::string pass_table(const std::filesystem::path& csv) {
  std::istringstream in(read_text(csv));
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() >= 6) out += f[1] + "," + f[2] + "," + f[5] + "\n";
  }
  return out;
}

TEST(ValidateCalibrator, AnEmptyCommandIsRefusedNotReadAsTheBuiltInCalibrator) {
  const TempDir dir("validate_calibrator_empty");
  const std::string suite = write_suite(dir);
  for (const char* cmd : {"''", "' '"}) {
    const auto r = run_gyrorig("validate " + suite + " --calibrator " + cmd + " --junit " +
                               (dir.path() / "j.xml").string());
    EXPECT_EQ(r.status, 2) << cmd << r.err;
    EXPECT_NE(r.err.find("--calibrator: is empty: give the command"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "j.xml"));
  }
}

// One 20 s case named `name`, judged on its polarity.
std::string write_one_case_suite(const TempDir& dir, const std::string& name) {
  testing::write_text(dir.path() / "s.yaml",
                      "suite: {name: ext}\ncases:\n  - name: \"" + name +
                          "\"\n    scene: " + testing::paper_scene() +
                          "\n    set: {trial.max_duration_s: 20}\n    expect:\n"
                          "      polarity: normal\n");
  return (dir.path() / "s.yaml").string();
}

// The probe's two injections through a case name (issue 19): refused with exit 2 before any
// command runs, and nothing touched.
TEST(ValidateCalibrator, ACaseNameCannotInjectACommand) {
  const TempDir dir("validate_inject");
  const std::vector<std::pair<std::string, std::string>> attacks = {
      {"a;touch X;b", "--calibrator \"true '{dir}'\""},
      {"a$(touch X)b", "--calibrator 'true \"{dir}\"'"}};
  for (const auto& [name, option] : attacks) {
    const std::string suite = write_one_case_suite(dir, name);
    const auto r =
        run_gyrorig("validate " + suite + " " + option, "cd " + dir.path().string() + ";");
    EXPECT_EQ(r.status, 2) << name << r.err;
    EXPECT_NE(r.err.find("cases[0].name: '" + name + "' must hold only"), std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "X")) << name;
  }
}

// {dir} bare, in '...' and in "...": the command is handed its seed's folder each time, with
// no quote of gyrorig's in the path.
TEST(ValidateCalibrator, TheFolderSurvivesTheUsersQuoting) {
  const TempDir dir("validate_quoting");
  const std::string suite = write_one_case_suite(dir, "c");
  const std::string where = calibrator("where.sh");
  for (const std::string& option :
       {"'" + where + " {dir}'", "\"" + where + " '{dir}'\"", "'" + where + " \"{dir}\"'"}) {
    const auto out = dir.path() / "out";
    const auto r =
        run_gyrorig("validate " + suite + " --out " + out.string() + " --calibrator " + option);
    EXPECT_EQ(r.status, 1) << option << r.err;
    EXPECT_NE(read_text(out / "criteria.csv")
                  .find("the calibrator exited with status 3: handed the seed's folder"),
              std::string::npos)
        << option << "\n"
        << read_text(out / "criteria.csv");
  }
}

TEST(ValidateCalibrator, PythonLeastSquaresGivesTheBuiltInTable) {
  TempDir dir("validate_ext");
  const std::string suite = write_suite(dir);
  const auto builtin = run_gyrorig("validate " + suite + " --out " + (dir.path() / "a").string());
  const auto ext =
      run_gyrorig("validate " + suite + " --out " + (dir.path() / "b").string() +
                  " --calibrator '/usr/bin/python3 " + calibrator("least_squares.py") + " {dir}'");
  EXPECT_EQ(builtin.status, 1) << builtin.out << builtin.err;  // the {max: 0} of the IDG-300
  EXPECT_EQ(ext.status, builtin.status) << ext.out << ext.err;
  const std::string table = pass_table(dir.path() / "a" / "criteria.csv");
  EXPECT_NE(table.find("idg300,least_squares.scale_V_per_dps max,0\n"), std::string::npos) << table;
  EXPECT_NE(table.find("idg500,least_squares.scale_V_per_dps max,1\n"), std::string::npos) << table;
  EXPECT_EQ(pass_table(dir.path() / "b" / "criteria.csv"), table);
  // Its stderr is kept in the report.
  EXPECT_NE(read_text(dir.path() / "b" / "report.html").find("least_squares.py: Kc = "),
            std::string::npos);
}

// gyrorig's own calibrate as the external calibrator, on the encoder rig: its encoder.* and
// all_references.* criteria are judged from its calibration.json as the built-in ones are
// (before, only the pot's methods were read, and these read "no value": failed).
TEST(ValidateCalibrator, TheEncodersAndEveryReferencesCriteriaAreJudgedFromItsFile) {
  TempDir dir("validate_ext_encoder");
  testing::write_text(dir.path() / "s.yaml",
                      "suite: {name: ext}\ncases:\n  - name: enc\n    scene: " +
                          testing::paper_scene("paper_idg300_encoder.yaml") +
                          "\n    set: {trial.max_duration_s: 30, calibrate.bootstrap_replicates: "
                          "50}\n    seeds: 2\n    expect:\n"
                          "      encoder.least_squares.scale_err_pct: {abs_max: 1.0}\n"
                          "      all_references.least_squares.scale_err_pct: {abs_max: 1.0}\n"
                          "      encoder.integrated.scale_V_per_dps: {max: 0}\n");
  const std::string suite = (dir.path() / "s.yaml").string();
  const auto builtin = run_gyrorig("validate " + suite + " --out " + (dir.path() / "a").string());
  const auto ext = run_gyrorig("validate " + suite + " --out " + (dir.path() / "b").string() +
                               " --calibrator '" + std::string(GYRORIG_BINARY) +
                               " calibrate {dir} -q --no-figures --bootstrap 50'");
  EXPECT_EQ(builtin.status, 1) << builtin.out << builtin.err;  // the {max: 0}
  EXPECT_EQ(ext.status, builtin.status) << ext.out << ext.err;
  const std::string table = pass_table(dir.path() / "a" / "criteria.csv");
  EXPECT_NE(table.find("enc,encoder.least_squares.scale_err_pct abs_max,1\n"), std::string::npos)
      << table;
  EXPECT_NE(table.find("enc,all_references.least_squares.scale_err_pct abs_max,1\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("enc,encoder.integrated.scale_V_per_dps max,0\n"), std::string::npos)
      << table;
  EXPECT_EQ(pass_table(dir.path() / "b" / "criteria.csv"), table);
}

TEST(ValidateCalibrator, GarbageHangsAndCrashesAreFailedCasesWithReasons) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"garbage.sh", "{dir}/calibration.json: not JSON: "},
      {"hang.sh", "the calibrator ran over its 1 s limit: thinking forever"},
      {"crash.sh", "the calibrator died of signal 11 (exit status 139)"},
  };
  for (const auto& [script, reason] : bad) {
    TempDir dir("validate_ext");
    testing::write_text(
        dir.path() / "s.yaml",
        "suite: {name: ext}\ncases:\n  - name: c\n    scene: " + testing::paper_scene() +
            "\n    set: {trial.max_duration_s: 20}\n    expect:\n"
            "      polarity: normal\n");
    const auto out = dir.path() / "out";
    const auto r =
        run_gyrorig("validate " + (dir.path() / "s.yaml").string() + " --out " + out.string() +
                    " --calibrator-timeout 1 --calibrator '" + calibrator(script) + " {dir}'");
    EXPECT_EQ(r.status, 1) << script << r.err;
    const std::string csv = read_text(out / "criteria.csv");
    EXPECT_NE(csv.find("1 of 1 seeds did not finish (seed 0: failed: " + reason), std::string::npos)
        << script << "\n"
        << csv;
  }
}

}  // namespace
}  // namespace gyrorig
