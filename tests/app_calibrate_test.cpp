#include "calibrate_stage.hpp"

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "app_calib_fixtures.hpp"
#include "commands.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class AppCalibrate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("gyrorig_calibrate");
    test::write_synthetic_folder(dir_, test::paper_pair(), 2);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST_F(AppCalibrate, WritesTheDocumentedLayoutAndTheFigures) {
  const json j = calibrate_directory(dir_, CalibrateOptions{}, true);
  EXPECT_EQ(json::parse(slurp(dir_ / "calibration.json")), j);
  for (const char* k : {"slope_V_per_deg", "offset_V", "r2", "max_std_V"}) {
    EXPECT_TRUE(j["potentiometer"][k].is_number()) << k;
  }
  for (const char* k : {"omega_n_rad_s", "zeta", "damped_period_s"}) {
    EXPECT_TRUE(j["pendulum"][k].is_number()) << k;
  }
  // The synthetic swing is the paper's linear model with wn = 4.4 rad/s, zeta = 0.01.
  EXPECT_NEAR(j["pendulum"]["omega_n_rad_s"].get<double>(), 4.4, 0.005);
  EXPECT_NEAR(j["pendulum"]["zeta"].get<double>(), 0.01, 0.0002);
  ASSERT_EQ(j["gyros"].size(), 2u);
  const auto spec = test::paper_pair();
  for (const auto& truth : spec.gyros) {
    SCOPED_TRACE(truth.name);
    const json& g = j["gyros"][truth.name];
    ASSERT_TRUE(g.is_object());
    EXPECT_TRUE(g["zero_bias_V"]["value"].is_number());
    EXPECT_TRUE(g["zero_bias_V"]["std_error"].is_number());
    EXPECT_NEAR(g["zero_bias_V"]["value"].get<double>(), truth.zb_V, 1e-4);
    for (const char* m : {"histogram_mode", "least_squares", "total_least_squares", "integrated"}) {
      const json& e = g["scale_V_per_dps"][m];
      ASSERT_EQ(e["ci95"].size(), 2u) << m;
      EXPECT_LT(e["ci95"][0].get<double>(), e["value"].get<double>()) << m;
      EXPECT_GT(e["ci95"][1].get<double>(), e["value"].get<double>()) << m;
      EXPECT_NEAR(e["value"].get<double>(), truth.kc_V_per_dps, 0.01 * std::abs(truth.kc_V_per_dps))
          << m;
    }
    EXPECT_TRUE(g["polarity"].is_string());
    EXPECT_TRUE(g["verdict"].is_string());
    // The histogram is an output: its counts add up to the samples used.
    long total = g["histogram"]["outside"].get<long>();
    for (const auto& c : g["histogram"]["counts"]) total += c.get<long>();
    EXPECT_EQ(total, g["histogram"]["samples"].get<long>());
    EXPECT_EQ(g["histogram"]["edges_V_per_dps"].size(), g["histogram"]["counts"].size() + 1);
  }
  EXPECT_EQ(j["gyros"]["idg500_gyro_y"]["polarity"], "inverted");
  EXPECT_EQ(j["gyros"]["idg500_gyro_y"]["verdict"], "out_of_spec");
  EXPECT_EQ(j["gyros"]["idg300_gyro_y"]["verdict"], "in_spec");
  // Figures: PNG files, listed, no temporary left behind.
  const std::vector<std::string> expected{"fig3_pot_static.png", "fig4_idg300_gyro_y.png",
                                          "fig5_idg300_gyro_y.png", "fig4_idg500_gyro_y.png",
                                          "fig5_idg500_gyro_y.png"};
  EXPECT_EQ(j["figures"].get<std::vector<std::string>>(), expected);
  for (const auto& f : expected) {
    const std::string png = slurp(dir_ / f);
    ASSERT_GT(png.size(), 10000u) << f;
    EXPECT_EQ(png.substr(1, 3), "PNG") << f;
  }
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST_F(AppCalibrate, TableOneShowsEveryMethodAndTheVerdicts) {
  const std::string t = format_table1(calibrate_directory(dir_, CalibrateOptions{}, false));
  for (const char* s : {"idg300_gyro_y", "idg500_gyro_y", "histogram mode (paper)", "least squares",
                        "total least squares", "integrated", "2.0000 +- 10 %", "zero bias ZB",
                        "inverted", "out of spec", "in spec", "IDG-500"}) {
    EXPECT_NE(t.find(s), std::string::npos) << s << "\n" << t;
  }
  EXPECT_NE(t.find("1.90"), std::string::npos) << t;
  EXPECT_NE(t.find("-0.83"), std::string::npos) << t;
}

TEST_F(AppCalibrate, TheBudgetTableShowsEverySourceAndItsTotalPerGyro) {
  const nlohmann::json cal = calibrate_directory(dir_, CalibrateOptions{}, false);
  const std::string t = format_budget_table(cal);
  for (const char* s : {"idg300_gyro_y", "idg500_gyro_y", "gyro_noise", "reference_scale", "clock",
                        "combined u_c", "expanded U (95 %)", "dominant"}) {
    EXPECT_NE(t.find(s), std::string::npos) << s << "\n" << t;
  }
  // The combined row is calibration.json's combined_pct, to the table's four decimals.
  const double pct = cal["gyros"]["idg300_gyro_y"]["uncertainty_budget"]["combined_pct"];
  EXPECT_NE(t.find(fmt::format("{:.4f}", pct)), std::string::npos) << t;
  // No budget, no table.
  nlohmann::json bare = cal;
  for (auto& [name, g] : bare["gyros"].items()) g.erase("uncertainty_budget");
  EXPECT_EQ(format_budget_table(bare), "");
}

TEST(ReferencesTable, ShowsEachReferenceItsWeightTheCombinedKcAndADisagreement) {
  using nlohmann::json;
  json agree = {{"references",
                 {{{"reference", "potentiometer"}, {"kc_V_per_dps", 1.9e-3}, {"weight", 0.1}},
                  {{"reference", "encoder"}, {"kc_V_per_dps", 1.8995e-3}, {"weight", 0.9}}}},
                {"kc_V_per_dps", {{"value", 1.89955e-3}, {"ci95", {1.899e-3, 1.9001e-3}}}},
                {"agreement", {{{"normalized_error", 0.31}, {"disagree", false}}}}};
  json cal = {{"gyros", {{"idg300_gyro_y", {{"all_references", agree}}}}}};
  const std::string t = format_references_table(cal);
  for (const char* s : {"idg300_gyro_y", "potentiometer (weight)", "1.9000 (0.100)",
                        "1.8995 (0.900)", "1.8996 [1.8990, 1.9001]", "+0.31"}) {
    EXPECT_NE(t.find(s), std::string::npos) << s << "\n" << t;
  }
  EXPECT_EQ(t.find("DISAGREE"), std::string::npos) << t;
  cal["gyros"]["idg300_gyro_y"]["all_references"]["agreement"][0] = {{"normalized_error", -1.7},
                                                                     {"disagree", true}};
  EXPECT_NE(format_references_table(cal).find("-1.70 DISAGREE"), std::string::npos);
  cal["gyros"]["idg300_gyro_y"]["all_references"] = {{"absent_reason", "no part of its own"}};
  EXPECT_NE(format_references_table(cal).find("- (no part of its own)"), std::string::npos);
  // One reference only: no table.
  cal["gyros"]["idg300_gyro_y"].erase("all_references");
  EXPECT_EQ(format_references_table(cal), "");
}

TEST_F(AppCalibrate, SameInputSameSeedSameBytes) {
  CalibrateOptions o;
  calibrate_directory(dir_, o, false);
  const std::string a = slurp(dir_ / "calibration.json");
  calibrate_directory(dir_, o, false);
  EXPECT_EQ(slurp(dir_ / "calibration.json"), a);
}

// Released from -51 deg the swing reaches past the static table's -40 ... 40 deg, where the pot's
// fit is extrapolated (+0.02 % on Kc with an exact protractor, docs/design.md): calibrate says
// so. The paper's own -40 deg stays inside and says nothing.
TEST(AppCalibrateNote, ASwingBeyondTheStaticTableIsNamed) {
  for (const char* release : {"-51", "-40"}) {
    testing::TempDir dir("calibrate_note");
    const auto sim =
        testing::run_gyrorig("simulate --out " + dir.str() + " --no-figures" +
                             " --set trial.max_duration_s=12 --set trial.release_deg=" + release);
    ASSERT_EQ(sim.status, 0) << sim.err;
    const auto cal = testing::run_gyrorig("calibrate " + dir.str() + " --no-figures");
    ASSERT_EQ(cal.status, 0) << cal.err;
    const bool named =
        cal.err.find("beyond the static table's -40.0 ... 40.0 deg") != std::string::npos;
    EXPECT_EQ(named, std::string(release) == "-51") << release << ": " << cal.err;
  }
}

TEST_F(AppCalibrate, CommandExitsWithStatusTwoAndWritesNothingOnBadInput) {
  // Duplicate a time stamp in line 10.
  {
    auto text = slurp(dir_ / "recording.csv");
    std::size_t pos = 0;
    for (int line = 1; line < 10; ++line) pos = text.find('\n', pos) + 1;
    text.replace(pos, text.find(',', pos) - pos, "0.035");
    std::ofstream(dir_ / "recording.csv") << text;
  }
  const std::string d = dir_.string();
  const char* argv[] = {"gyrorig", "calibrate", d.c_str()};
  EXPECT_EQ(run_cli(3, argv), 2);
  EXPECT_FALSE(fs::exists(dir_ / "calibration.json"));
  EXPECT_FALSE(fs::exists(dir_ / "fig3_pot_static.png"));
  const char* bad_opt[] = {"gyrorig", "calibrate", d.c_str(), "--gyro", "nocolumn"};
  EXPECT_EQ(run_cli(5, bad_opt), 2);
}

TEST_F(AppCalibrate, CommandWritesWhereAskedAndHonoursMethodOptions) {
  const std::string d = dir_.string(), out = (dir_ / "other.json").string();
  const char* argv[] = {"gyrorig",      "calibrate",   d.c_str(),     "--out",     out.c_str(),
                        "--no-figures", "-q",          "--pot-order", "1",         "--bootstrap",
                        "50",           "--cutoff-Hz", "3",           "--stop-Hz", "6"};
  ASSERT_EQ(run_cli(15, argv), 0);
  const json j = json::parse(slurp(out));
  EXPECT_EQ(j["potentiometer"]["order"], 1);
  EXPECT_EQ(j["options"]["bootstrap_replicates"], 50);
  EXPECT_DOUBLE_EQ(j["zplp"]["cutoff_Hz"].get<double>(), 3.0);
  EXPECT_FALSE(fs::exists(dir_ / "calibration.json"));
  EXPECT_FALSE(fs::exists(dir_ / "fig3_pot_static.png"));
}

}  // namespace
}  // namespace gyrorig::app
