// gyrorig calibrate --camera as a user runs it: Kc against the optical angle of the rendered
// frames of a simulated trial, checked against the simulator's truth, and the missing-frames
// error.
#include "camera_stage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig {
namespace {

using nlohmann::json;

// The slope the camera fit must find for a gyro whose output follows w + k w^3 (the sensors'
// cubic nonlinearity, k = p / 100 / 0.4 / FS^2, rate_gyro.cpp): a least-squares line through
// the intervals, whose weights are dtheta^2 ~ w^2 T^2, has slope 1 + k sum w^4 / sum w^2 over
// the frames. The true rates of the frames are in frames_truth.csv (which the tracker never
// reads).
double expected_scale(const std::filesystem::path& dir, const json& gyro_truth) {
  const double fs = gyro_truth.at("full_scale_dps").get<double>();
  const double k = 0.01 * gyro_truth.at("nonlinearity_pct_fs").get<double>() / 0.4 / (fs * fs);
  std::ifstream in(dir / "frames_truth.csv");
  std::string line;
  std::getline(in, line);
  double s2 = 0.0, s4 = 0.0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int c = 0; c < 4 && std::getline(row, cell, ','); ++c) {
    }
    const double w = std::stod(cell);  // omega_dps, the fourth column
    s2 += w * w;
    s4 += w * w * w * w;
  }
  return gyro_truth.at("pivot_scale_V_per_dps").get<double>() * (1.0 + k * s4 / s2);
}

TEST(CameraStage, CalibratesAgainstTheRenderedFramesAndNeedsThem) {
  testing::TempDir dir("camera_stage");
  const auto sim = testing::run_gyrorig("simulate --out " + dir.str() +
                                        " --frames --set trial.max_duration_s=6"
                                        " --set trial.rest_s=1");
  ASSERT_EQ(sim.status, 0) << sim.err;
  const auto cal = testing::run_gyrorig("calibrate " + dir.str() + " --camera --no-figures");
  ASSERT_EQ(cal.status, 0) << cal.err;
  EXPECT_NE(cal.out.find("camera (optical angle)"), std::string::npos) << cal.out;

  const json c = json::parse(testing::read_text(dir.path() / "calibration.json"));
  const json truth = json::parse(testing::read_text(dir.path() / "truth.json"));
  const json& g = c.at("gyros").at("idg300_gyro_y").at("scale_V_per_dps");
  const json& cam = g.at("camera");
  const double kc = cam.at("value").get<double>();
  const double lo = cam.at("ci95")[0].get<double>(), hi = cam.at("ci95")[1].get<double>();
  const double linear = truth.at("sensors").at("idg300_gyro_y").at("pivot_scale_V_per_dps");
  const double expected = expected_scale(dir.path(), truth.at("sensors").at("idg300_gyro_y"));
  // The preset's 1 % FS nonlinearity lifts the best line over this swing by ~0.2 %; a fit that
  // missed it would still be within 0.3 % of the linear truth, so it is checked separately.
  EXPECT_GT(expected / linear - 1.0, 1e-3);
  // The camera interval (half-width ~0.17 % here: the tracker's sub-pixel angle errors, which
  // persist over frames) must cover the slope the gyro really has over the swing, and its
  // value lie within 0.3 % of it: well under the 10 % datasheet tolerance it is to judge, and
  // the pot methods' own intervals (~0.4 %) here.
  EXPECT_LE(lo, expected);
  EXPECT_GE(hi, expected);
  // Covering it by being narrow, not wide: twice the 0.17 % half-width seen here, so an
  // interval grown twofold fails while staying under the pot methods' ~0.4 %.
  EXPECT_LT(0.5 * (hi - lo), 3.5e-3 * std::abs(expected));
  EXPECT_NEAR(kc / expected, 1.0, 3e-3);
  // Two independent references of one gyro agree: camera and pot least squares within the
  // pot's interval.
  const json& ls = g.at("least_squares");
  EXPECT_GE(kc, ls.at("ci95")[0].get<double>());
  EXPECT_LE(kc, ls.at("ci95")[1].get<double>());
  // Its fit with the cubic beside the line gives the scale at zero rate, within 0.3 % of the
  // linear truth where the line is lifted by the bend; its error's two parts make it up.
  const json& zero = cam.at("zero_rate");
  EXPECT_NEAR(zero.at("kc_V_per_dps").get<double>() / linear, 1.0, 3e-3);
  EXPECT_NEAR(std::hypot(zero.at("kc_gyro_std_V_per_dps").get<double>(),
                         zero.at("kc_optical_std_V_per_dps").get<double>()),
              zero.at("std_error").get<double>(), 1e-12);
  EXPECT_GT(zero.at("cubic_V_per_dps3").get<double>(), 0.0);  // the preset bends upward
  // The camera is not one of the combination's references (docs/calibrate.md says why).
  EXPECT_FALSE(c.at("gyros").at("idg300_gyro_y").contains("all_references"));
  // Every frame accounted for: used, refused by the tracker (the arm hides a marker), or past
  // the recording's last sample.
  std::ifstream frames(dir.path() / "frames.csv");
  int rows = -1;
  for (std::string line; std::getline(frames, line);) rows += line.empty() ? 0 : 1;
  EXPECT_EQ(cam.at("frames_used").get<int>() + cam.at("frames_rejected").get<int>() +
                cam.at("frames_outside_recording").get<int>(),
            rows);
  EXPECT_GT(cam.at("frames_used").get<int>(), rows / 2);

  // Without the camera's files: exit 2, the file named, how to make it, nothing written.
  const std::string before = testing::read_text(dir.path() / "calibration.json");
  std::filesystem::remove(dir.path() / "camera.json");
  const auto no_cam = testing::run_gyrorig("calibrate " + dir.str() + " --camera --no-figures");
  EXPECT_EQ(no_cam.status, 2);
  EXPECT_NE(no_cam.err.find("camera.json not found"), std::string::npos) << no_cam.err;
  EXPECT_NE(no_cam.err.find("gyrorig simulate --frames"), std::string::npos) << no_cam.err;
  std::filesystem::remove(dir.path() / "frames.csv");
  const auto no_csv = testing::run_gyrorig("calibrate " + dir.str() + " --camera --no-figures");
  EXPECT_EQ(no_csv.status, 2);
  EXPECT_NE(no_csv.err.find("frames.csv not found"), std::string::npos) << no_csv.err;
  EXPECT_EQ(testing::read_text(dir.path() / "calibration.json"), before);
  // Without --camera the folder still calibrates, and the camera key is absent.
  ASSERT_EQ(testing::run_gyrorig("calibrate " + dir.str() + " --no-figures -q").status, 0);
  const json plain = json::parse(testing::read_text(dir.path() / "calibration.json"));
  EXPECT_FALSE(plain["gyros"]["idg300_gyro_y"]["scale_V_per_dps"].contains("camera"));
}

// Issue 20, item 8: a logger whose crystal runs 1 % slow makes every Kc 1 % low, and nothing
// in the recording shows it. The camera's frame times show it: the logger's rate must come out
// within 4 of its own standard errors of 1 / 1.01, and every pot method's Kc within the issue's
// 0.05 % of what the same seed gives with an exact logger clock (the same noise draws, so what
// is left is the clock fit's ~15 ppm and where the samples fall). Without --camera the same
// folder is ~1 % low, so the comparison can fail.
TEST(CameraStage, TimesASlowLoggerClockByTheFramesAndCorrectsEveryKc) {
  testing::TempDir slow("camera_clock_slow"), exact("camera_clock_exact");
  const std::string scene = std::string(GYRORIG_TEST_DATA_DIR) + "/../../scenes/paper_idg500.yaml";
  const std::string common = " --seed 3 --no-figures --set trial.release_deg=-40";
  auto sim = testing::run_gyrorig("simulate " + scene + " --out " + slow.str() + common +
                                  " --frames --set sensors.logger.clock_drift_ppm=10000");
  ASSERT_EQ(sim.status, 0) << sim.err;
  sim = testing::run_gyrorig("simulate " + scene + " --out " + exact.str() + common +
                             " --set sensors.logger.clock_drift_ppm=0");
  ASSERT_EQ(sim.status, 0) << sim.err;
  const auto plain = testing::run_gyrorig("calibrate " + slow.str() + " --no-figures -q");
  ASSERT_EQ(plain.status, 0) << plain.err;
  const json uncorrected = json::parse(testing::read_text(slow.path() / "calibration.json"));
  const auto cal = testing::run_gyrorig("calibrate " + slow.str() + " --camera --no-figures -q");
  ASSERT_EQ(cal.status, 0) << cal.err;
  EXPECT_NE(cal.err.find("beyond +-50.0 ppm"), std::string::npos) << cal.err;
  ASSERT_EQ(testing::run_gyrorig("calibrate " + exact.str() + " --no-figures -q").status, 0);
  const json c = json::parse(testing::read_text(slow.path() / "calibration.json"));
  const json e = json::parse(testing::read_text(exact.path() / "calibration.json"));

  const json& clock = c.at("logger_clock");
  const double ppm = clock.at("rate_error_ppm"), u_ppm = clock.at("rate_error_std_ppm");
  EXPECT_LT(u_ppm, 50.0);
  EXPECT_NEAR(ppm, (1.0 / 1.01 - 1.0) * 1e6, 4.0 * u_ppm);
  const auto kc = [](const json& j, const char* method) {
    return j.at("gyros")
        .at("idg500_gyro_y")
        .at("scale_V_per_dps")
        .at(method)
        .at("value")
        .get<double>();
  };
  for (const char* m : {"least_squares", "total_least_squares", "integrated"}) {
    EXPECT_NEAR(kc(c, m) / kc(e, m), 1.0, 5e-4) << m;
    EXPECT_LT(kc(uncorrected, m) / kc(e, m), 1.0 - 9e-3) << m;
  }
  bool fit_line = false;
  for (const json& line : c.at("gyros").at("idg500_gyro_y").at("uncertainty_budget").at("lines"))
    fit_line = fit_line || line.at("source") == "clock_fit";
  EXPECT_TRUE(fit_line);
}

TEST(CameraStage, RequireCameraFilesNamesWhatIsMissing) {
  testing::TempDir dir("camera_files");
  try {
    app::require_camera_files(dir.path());
    FAIL() << "no error for an empty folder";
  } catch (const app::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frames.csv not found"), std::string::npos) << e.what();
  }
  std::ofstream(dir.path() / "frames.csv") << "frame,t_s\n";
  std::ofstream(dir.path() / "camera.json") << "{}";
  try {
    app::require_camera_files(dir.path());
    FAIL() << "no error without frames/";
  } catch (const app::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frames/ not found"), std::string::npos) << e.what();
  }
  std::filesystem::create_directories(dir.path() / "frames");
  EXPECT_NO_THROW(app::require_camera_files(dir.path()));
}

}  // namespace
}  // namespace gyrorig
