// scenes/paper_idg300_tilt.yaml end to end through the command line: simulate writes the
// accelerometer's columns and its six faces, calibrate works from the files alone and fits
// the pot against the accelerometer (calibration.json says so), and Kc lands on the as-built
// truth; the accelerometer named but its columns gone is refused, exit 2, nothing written.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app_calib_fixtures.hpp"
#include "app_run_cli.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

class TiltScene : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("gyrorig_tilt");
    const std::string scene = std::string(GYRORIG_SCENES_DIR) + "/paper_idg300_tilt.yaml";
    ASSERT_EQ(test::run_cli_captured({"simulate", scene, "--out", dir_.string()}).status, 0);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TiltScene, CalibratesThePotAgainstTheAccelerometerFromTheFilesAlone) {
  EXPECT_NE(
      slurp(dir_ / "pot_static.csv").find("idg300_accel_x_V,idg300_accel_x_std_V,idg300_accel_z_V"),
      std::string::npos);
  ASSERT_TRUE(fs::exists(dir_ / "accel_six_position.csv"));
  // Nothing of the truth may help: calibrate from a copy without truth.json or scene.yaml.
  const fs::path lab = dir_ / "lab";
  fs::create_directory(lab);
  for (const char* f :
       {"recording.csv", "recording.json", "pot_static.csv", "accel_six_position.csv"}) {
    fs::copy_file(dir_ / f, lab / f);
  }
  ASSERT_EQ(test::run_cli_captured({"calibrate", lab.string(), "--no-figures", "-q"}).status, 0);
  const json c = json::parse(slurp(lab / "calibration.json"));
  const json& pot = c["potentiometer"];
  EXPECT_EQ(pot["reference"], "accelerometer");
  EXPECT_EQ(pot["source"], "pot_static table against the accelerometer");
  EXPECT_EQ(pot["accelerometer"]["angle_deg"].size(), 45u);
  EXPECT_GT(pot["slope_systematic_std_V_per_deg"].get<double>(), 0.0);
  // The protractor's 0.25 deg setting errors show as the references' disagreement.
  EXPECT_NEAR(pot["accelerometer"]["minus_protractor_std_deg"].get<double>(), 0.25, 0.1);
  const json truth = json::parse(slurp(dir_ / "truth.json"));
  const double kc = truth["sensors"]["idg300_gyro_y"]["pivot_scale_V_per_dps"].get<double>();
  const double ls =
      c["gyros"]["idg300_gyro_y"]["scale_V_per_dps"]["least_squares"]["value"].get<double>();
  // The line's slope over the swing: the bend's +0.13 % on top of the reference's 0.02 %.
  EXPECT_NEAR(ls / kc - 1.0, 0.0013, 0.001);
}

TEST_F(TiltScene, TheAccelerometerNamedButItsColumnsGoneIsRefused) {
  std::istringstream in(slurp(dir_ / "pot_static.csv"));
  std::string out, line;
  while (std::getline(in, line)) {
    std::size_t cut = 0;
    for (int k = 0; k < 4; ++k) cut = line.find(',', cut) + 1;
    out += line.substr(0, cut - 1) + "\n";
  }
  std::ofstream(dir_ / "pot_static.csv", std::ios::binary) << out;
  const auto o = test::run_cli_captured({"calibrate", dir_.string(), "--no-figures", "-q"});
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("pot_static.csv"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("accelerometer"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "calibration.json"));
}

TEST_F(TiltScene, ANonFiniteAccelerometerValueIsRefusedByItsLineAndColumn) {
  std::string text = slurp(dir_ / "pot_static.csv");
  const std::size_t row3 = text.find('\n', text.find('\n', text.find('\n') + 1) + 1) + 1;
  const std::size_t last = text.rfind(',', text.find('\n', row3));
  text.replace(last + 1, text.find('\n', row3) - last - 1, "nan");
  std::ofstream(dir_ / "pot_static.csv", std::ios::binary) << text;
  const auto o = test::run_cli_captured({"calibrate", dir_.string(), "--no-figures", "-q"});
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("line 4"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "calibration.json"));
}

}  // namespace
}  // namespace gyrorig::app
