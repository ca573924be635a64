// External calibrators' plumbing (validate/src/process.cpp, external.cpp): the command line
// with its folder quoted, a command run with a time limit that kills its whole process group,
// and calibration.json read strictly, naming the key that is wrong.
#include "gyrorig/validate/external.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <thread>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/file_name.hpp"
#include "support/run_gyrorig.hpp"
#include "support/scene_error_of.hpp"

namespace gyrorig::validate {
namespace {

using testing::TempDir;

// The folder goes in bare, so any quoting the user wrote around {dir} hands over the same path;
// a folder a shell could read otherwise is refused.
TEST(External, TheFolderSurvivesAnyQuotingAndNoOtherIsHandedOver) {
  const std::string d = "/tmp/gyrorig-validate-Ab12Cd/case_1/seed_0";
  EXPECT_EQ(command_for("calib {dir} --in {dir}", d), "calib " + d + " --in " + d);
  EXPECT_EQ(command_for("calib '{dir}'", d), "calib '" + d + "'");
  EXPECT_EQ(command_for("calib \"{dir}\"", d), "calib \"" + d + "\"");
  EXPECT_EQ(command_for("calib", d), "calib " + d);
  for (const char* bad :
       {"/w/a;touch X;b/seed_0", "/w/a$(touch X)b/seed_0", "/a b/it's", "-rf/x"}) {
    EXPECT_THROW(command_for("calib '{dir}'", bad), core::InputError) << bad;
  }
}

TEST(External, TheSeedsFolderIsNewPrivateAndPortable) {
  const auto a = make_calibrator_work();
  const auto b = make_calibrator_work();
  EXPECT_NE(a, b);
  EXPECT_TRUE(std::filesystem::is_directory(a));
  EXPECT_TRUE(core::is_portable_path(a.string())) << a;
  EXPECT_NO_THROW(command_for("calib '{dir}'", a / "case" / "seed_0"));
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(External, RunsTheCommandAndKeepsItsOutput) {
  TempDir dir("external");
  const auto r = run_with_timeout("echo said >&2; exit 3", 10, dir.path() / "log");
  EXPECT_EQ(r.exit_status, 3);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.stderr_text, "said\n");
}

TEST(External, TimeLimitKillsTheWholeProcessGroup) {
  TempDir dir("external");
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_with_timeout("sleep 100 & echo $!; sleep 100", 0.3, dir.path() / "log");
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(r.timed_out);
  EXPECT_LT(took_s, 5.0);
  const int child = std::stoi(r.stderr_text);
  ASSERT_GT(child, 0);
  // The background child was in the group: gone (reaped by init once killed).
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    gone = ::kill(child, 0) != 0 && errno == ESRCH;
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << child;
}

std::string error_of(const std::string& json) {
  TempDir dir("external");
  testing::write_text(dir.path() / "calibration.json", json);
  const std::string e =
      testing::scene_error_of([&] { read_external_calibration(dir.path() / "calibration.json"); });
  return e.substr(e.find("calibration.json") + 16);
}

TEST(External, ReadsTheGyrosAndRefusesWhatIsWrong) {
  const std::string good =
      R"({"format": "gyrorig-calibration/1", "gyros": {"g": {"scale_V_per_dps":
         {"least_squares": {"value": 0.002, "ci95": [0.0019, 0.0021]}},
         "zero_bias_V": {"value": 1.5}, "polarity": "inverted", "verdict": "in_spec"}}})";
  TempDir dir("external");
  testing::write_text(dir.path() / "calibration.json", good);
  const auto c = read_external_calibration(dir.path() / "calibration.json");
  ASSERT_EQ(c.gyros.size(), 1u);
  EXPECT_EQ(c.gyros[0].name, "g");
  EXPECT_EQ(c.gyros[0].least_squares.ci95_hi, 0.0021);
  EXPECT_TRUE(std::isnan(c.gyros[0].histogram_mode.value));  // left out: no value
  EXPECT_EQ(c.gyros[0].verdict.polarity, core::Polarity::kInverted);
  // The anharmonic Kc reported absent with its reason reads as left out; a null value without
  // a reason is still refused.
  std::string absent = good;
  const std::string ls = R"({"least_squares")";
  absent.replace(
      absent.find(ls), ls.size(),
      R"({"anharmonic": {"value": null, "absent_reason": "too small"}, "least_squares")");
  testing::write_text(dir.path() / "calibration.json", absent);
  const auto a = read_external_calibration(dir.path() / "calibration.json");
  EXPECT_TRUE(std::isnan(a.gyros[0].anharmonic.value));
  EXPECT_EQ(a.gyros[0].least_squares.value, 0.002);
  std::string null_value = good;
  null_value.replace(null_value.find(ls), ls.size(),
                     R"({"anharmonic": {"value": null, "ci95": [0, 1]}, "least_squares")");
  EXPECT_EQ(error_of(null_value), ": gyros.g.scale_V_per_dps.anharmonic.value: expected a number");
  EXPECT_NE(error_of("{\"format\": ").find(": not JSON: "), std::string::npos);
  EXPECT_EQ(error_of(R"({"format": "x", "gyros": {}})"),
            ": format: expected \"gyrorig-calibration/1\"");
  std::string no_ci = good;
  const std::string ci = R"("ci95": [0.0019, 0.0021])";
  no_ci.replace(no_ci.find(ci), ci.size(), R"("ci95": 1)");
  EXPECT_EQ(error_of(no_ci),
            ": gyros.g.scale_V_per_dps.least_squares.ci95: expected [lo, hi], two numbers");
  std::string outside = good;
  outside.replace(outside.find("0.0021"), 6, "0.0019");
  outside.replace(outside.find("0.0019"), 6, "0.0015");
  EXPECT_EQ(error_of(outside),
            ": gyros.g.scale_V_per_dps.least_squares.ci95: must hold the value: lo <= value <= hi");
  std::string word = good;
  word.replace(word.find("inverted"), 8, "upside");
  EXPECT_EQ(error_of(word), ": gyros.g.polarity: expected normal, inverted or unknown");
  TempDir empty("external");
  EXPECT_NE(testing::scene_error_of([&] {
              read_external_calibration(empty.path() / "calibration.json");
            }).find("the calibrator wrote no calibration.json"),
            std::string::npos);
}

// A calibrator that also reports the encoder's Kc and every reference at once is judged on
// them too (before, only the pot's methods were read, and encoder.* criteria read "no value").
TEST(External, ReadsTheEncodersAndEveryReferencesKcWhereTheyAreReported) {
  const std::string two =
      R"({"format": "gyrorig-calibration/1", "gyros": {
         "a": {"scale_V_per_dps": {"least_squares": {"value": 0.002, "ci95": [0.0019, 0.0021]}},
               "zero_bias_V": {"value": 1.5}, "polarity": "normal", "verdict": "in_spec",
               "encoder": {"scale_V_per_dps":
                 {"least_squares": {"value": 0.00201, "ci95": [0.00200, 0.00202]}}},
               "all_references": {"kc_V_per_dps": {"value": 0.002005, "ci95": [0.0020, 0.00201]}}},
         "b": {"scale_V_per_dps": {"integrated": {"value": 0.003, "ci95": [0.0029, 0.0031]}},
               "zero_bias_V": {"value": 1.4}, "polarity": "normal", "verdict": "in_spec",
               "all_references": {"absent_reason": "opposite signs"}}}})";
  TempDir dir("external");
  const auto file = dir.path() / "calibration.json";
  testing::write_text(file, two);
  const auto c = read_external_calibration(file);
  ASSERT_EQ(c.gyros.size(), 2u);
  ASSERT_TRUE(c.encoder.has_value());
  ASSERT_EQ(c.encoder->gyros.size(), 2u);
  EXPECT_EQ(c.encoder->gyros[0].least_squares.value, 0.00201);
  EXPECT_EQ(c.encoder->gyros[0].least_squares.ci95_lo, 0.00200);
  EXPECT_TRUE(std::isnan(c.encoder->gyros[1].least_squares.value));  // b reports none
  ASSERT_EQ(c.combined.size(), 2u);
  EXPECT_TRUE(c.combined[0].absent_reason.empty());
  EXPECT_EQ(c.combined[0].kc_V_per_dps.value, 0.002005);
  EXPECT_EQ(c.combined[0].kc_V_per_dps.ci95_hi, 0.00201);
  EXPECT_EQ(c.combined[1].absent_reason, "opposite signs");
  // Without either block nothing is made up.
  testing::write_text(file,
                      R"({"format": "gyrorig-calibration/1", "gyros": {"g": {"scale_V_per_dps":
         {"least_squares": {"value": 0.002, "ci95": [0.0019, 0.0021]}},
         "zero_bias_V": {"value": 1.5}, "polarity": "normal", "verdict": "in_spec"}}})");
  const auto pot_only = read_external_calibration(file);
  EXPECT_FALSE(pot_only.encoder.has_value());
  EXPECT_TRUE(pot_only.combined.empty());
  // Read as strictly as the pot's: the key that is wrong is named.
  std::string wrong = two;
  wrong.replace(wrong.find("0.00200, 0.00202"), 16, "0.00202, 0.00203");
  EXPECT_EQ(error_of(wrong),
            ": gyros.a.encoder.scale_V_per_dps.least_squares.ci95: must hold the value: lo <= "
            "value <= hi");
  wrong = two;
  wrong.replace(wrong.find(R"("kc_V_per_dps")"), 14, R"("kc")");
  EXPECT_EQ(error_of(wrong),
            ": gyros.a.all_references.kc_V_per_dps: expected {\"value\": ..., \"ci95\": [lo, hi]}");
}

}  // namespace
}  // namespace gyrorig::validate
