// The sensors stage's files, parsed back: recording.csv on the ADC grid with the documented
// columns, recording.json's layout and nominal values, pot_static.csv, the truth section;
// byte-identical for a seed, different across seeds, and a new channel leaving the others'
// columns unchanged. Synthetic motion keeps it fast (the physics has its own tests).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "gyrorig/core/units.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/recording_files.hpp"
#include "gyrorig/io/truth_files.hpp"
#include "gyrorig/pipeline/trial.hpp"
#include "gyrorig/scene/scene.hpp"
#include "support/run_gyrorig.hpp"
#include "support/sensors_fixtures.hpp"

namespace gyrorig::app {
namespace {

using gyrorig::testing::read_text;
using gyrorig::testing::TempDir;
using nlohmann::json;

// What simulate writes of the sensors (recording.csv, recording.json, pot_static.csv), and
// truth.json's sensors section.
json record_sensors(const scene::Scene& s, const sensors::MotionTruth& m, std::uint64_t seed,
                    const std::filesystem::path& dir) {
  const pipeline::SensorsResult r = pipeline::record_sensors(s, m, seed);
  io::ensure_directory(dir);
  io::write_file_atomic(dir / "recording.csv", io::recording_csv(r.recording));
  io::write_file_atomic(dir / "recording.json", io::recording_json(s, r.recording).dump(2) + "\n");
  io::write_file_atomic(dir / "pot_static.csv", io::pot_static_csv(r.pot_static));
  return io::sensors_truth_json(s, r.recording, r.pot_static, r.gyro_truth, m.rate_Hz);
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::istringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

scene::Scene scene_of(const std::string& file, const std::vector<std::string>& sets = {}) {
  return scene::load_scene(std::string(GYRORIG_SCENES_DIR) + "/" + file, sets);
}

sensors::MotionTruth motion() {
  gyrorig::testing::Swing w;
  w.duration_s = 10.0;
  return gyrorig::testing::swing_motion(w);
}

// One recording of the IDG-300 scene, with recording.json parsed back: each test below
// checks one of the files, so a failure names the file.
struct Idg300Recording {
  TempDir dir{"stage"};
  json truth = record_sensors(scene_of("paper_idg300.yaml"), motion(), 1, dir.path());
  json rec = json::parse(read_text(dir.path() / "recording.json"));
};

TEST(SensorsStage, WritesRecordingCsvOnTheAdcGrid) {
  const Idg300Recording r;
  const Csv csv = parse_csv(read_text(r.dir.path() / "recording.csv"));
  EXPECT_EQ(csv.header,
            (std::vector<std::string>{"t_s", "pot_V", "idg300_gyro_x_V", "idg300_gyro_y_V",
                                      "idg300_accel_x_V", "idg300_accel_y_V", "idg300_accel_z_V"}));
  ASSERT_EQ(csv.rows.size(), 2001u);  // 10 s at 200 Hz
  const double lsb = r.rec["adc"]["lsb_V"].get<double>();
  EXPECT_DOUBLE_EQ(lsb, 3.3 / 4096);
  for (std::size_t n = 0; n < csv.rows.size(); ++n) {
    ASSERT_EQ(csv.rows[n].size(), 7u);
    EXPECT_EQ(csv.rows[n][0], static_cast<double>(n) / 200.0);  // the logger's own clock
    for (std::size_t c = 1; c < 7; ++c) {
      // Written with enough digits to read back exactly on the grid.
      const double code = csv.rows[n][c] / lsb;
      ASSERT_EQ(csv.rows[n][c], std::round(code) * lsb) << n << " " << c;
      ASSERT_GE(code, 0.0);
      ASSERT_LE(code, 4095.0);
    }
  }
}

TEST(SensorsStage, WritesRecordingJsonAsDocumented) {
  const Idg300Recording r;
  const json& rec = r.rec;
  EXPECT_EQ(rec["format"], "gyrorig-recording/1");
  EXPECT_EQ(rec["sample_rate_Hz"], 200.0);
  EXPECT_EQ(rec["samples"], 2001);
  EXPECT_EQ(rec["adc"]["bits"], 12);
  EXPECT_EQ(rec["channel_skew_s"], 2e-5);
  EXPECT_NEAR(rec["release_t_s"].get<double>(), 2.0, 1e-3);  // on the logger's drifting clock
  ASSERT_EQ(rec["rest_periods"].size(), 1u);
  EXPECT_EQ(rec["rest_periods"][0]["start_s"], 0.0);
  EXPECT_LT(rec["rest_periods"][0]["end_s"].get<double>(), 2.0);
  EXPECT_EQ(rec["rest_periods"][0]["what"], "held at the stopper");
  const json& ch = rec["channels"];
  ASSERT_EQ(ch.size(), 6u);
  EXPECT_EQ(ch[0]["name"], "pot");
  EXPECT_EQ(ch[0]["kind"], "potentiometer");
  const json& gy = ch[2];
  EXPECT_EQ(gy["name"], "idg300_gyro_y");
  EXPECT_EQ(gy["column"], "idg300_gyro_y_V");
  EXPECT_EQ(gy["kind"], "gyro");
  EXPECT_EQ(gy["part"], "IDG-300");
  EXPECT_EQ(gy["axis"], "y");
  EXPECT_EQ(gy["calibrate"], true);  // board y lies on the pivot axis in the default mounting
  EXPECT_EQ(gy["pivot_axis_sign"], 1);
  EXPECT_EQ(gy["nominal_scale_V_per_dps"], 0.002);  // the datasheet, never the as-built 0.0019
  EXPECT_EQ(gy["nominal_zero_rate_V"], 1.5);
  EXPECT_EQ(gy["full_scale_dps"], 500.0);
  EXPECT_EQ(ch[1]["calibrate"], false);
  EXPECT_FALSE(ch[1].contains("pivot_axis_sign"));
  EXPECT_EQ(ch[3]["kind"], "accelerometer");
  EXPECT_EQ(ch[3]["part"], "ADXL330");
}

TEST(SensorsStage, WritesPotStaticAsDocumented) {
  const Idg300Recording r;
  const Csv pot = parse_csv(read_text(r.dir.path() / "pot_static.csv"));
  EXPECT_EQ(pot.header, (std::vector<std::string>{"trial", "angle_deg", "pot_V", "pot_std_V"}));
  ASSERT_EQ(pot.rows.size(), 45u);
  EXPECT_EQ(pot.rows[0][0], 1.0);
  EXPECT_EQ(pot.rows[0][1], -40.0);
  EXPECT_EQ(pot.rows[44][0], 5.0);
  EXPECT_EQ(pot.rows[44][1], 40.0);
  // At +40 deg: the scene's offset 1.2 deg, 1 % linearity (P3 at x = 41.2 / 150), gain 2.97
  // and 1.2 mV input offset; one hold's setting error (0.25 deg, 7.4 mV) within 5 sigma.
  const double x = 41.2 / 150.0, u = 0.5 + 0.5 * x + 0.01 * 0.5 * x * (5 * x * x - 3);
  EXPECT_NEAR(pot.rows[44][2], 1.65 + 2.97 * (3.3 * u - 1.65) + 3.97 * 0.0012, 0.04);
}

// The truth: as-built values keyed by channel name.
TEST(SensorsStage, WritesTheTruthSection) {
  const Idg300Recording r;
  const json& truth = r.truth;
  EXPECT_EQ(truth["idg300_gyro_y"]["scale_V_per_dps"], 0.0019);
  EXPECT_EQ(truth["idg300_gyro_y"]["zero_rate_V"], 1.487);
  EXPECT_NEAR(truth["idg300_gyro_y"]["pivot_scale_V_per_dps"].get<double>(), 0.0019, 1e-6);
  EXPECT_EQ(truth["idg300_gyro_x"]["zero_rate_V"], 1.52);
  for (const char* k : {"noise_density_dps_per_rtHz", "bias_instability_dps",
                        "rate_random_walk_dps_per_rts", "rest_zero_rate_V", "lpf"}) {
    EXPECT_TRUE(truth["idg300_gyro_y"].contains(k)) << k;
  }
  EXPECT_EQ(truth["pot"]["opamp"]["gain"], 2.97);
  EXPECT_EQ(truth["pot"]["static_table"].size(), 9u);
  EXPECT_EQ(truth["idg300_accel_z"]["zero_g_V"], 1.521);
  EXPECT_EQ(truth["logger"]["clock_drift_ppm"], 20.0);
  EXPECT_EQ(truth["pot_static"]["holds"].size(), 45u);
}

TEST(SensorsStage, InvertedIdg500IsCalibratedAgainstThePivot) {
  TempDir dir("stage500");
  const json truth = record_sensors(scene_of("paper_idg500.yaml"), motion(), 1, dir.path());
  const json rec = json::parse(read_text(dir.path() / "recording.json"));
  EXPECT_EQ(rec["channels"][2]["name"], "idg500_gyro_y");
  EXPECT_EQ(rec["channels"][2]["calibrate"], true);
  EXPECT_EQ(rec["channels"][2]["nominal_scale_V_per_dps"], 0.002);
  EXPECT_EQ(truth["idg500_gyro_y"]["scale_V_per_dps"], -0.00083);
  // The recorded output falls when the pendulum's rate rises: a least-squares slope of the
  // y column against theta dot is near -0.83 mV/(deg/s).
  const Csv csv = parse_csv(read_text(dir.path() / "recording.csv"));
  gyrorig::testing::Swing w;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& row : csv.rows) {
    const double x = gyrorig::testing::swing_rate_rad_s(w, row[0]) * 180 / core::kPi, y = row[3];
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double n = static_cast<double>(csv.rows.size());
  EXPECT_NEAR((n * sxy - sx * sy) / (n * sxx - sx * sx), -0.00083, 0.00003);
}

TEST(SensorsStage, SameSeedSameBytesOtherSeedDifferent) {
  TempDir a("seed_a"), b("seed_b"), c("seed_c");
  const scene::Scene s = scene_of("paper_idg300.yaml");
  const auto m = motion();
  const json ta = record_sensors(s, m, 3, a.path());
  const json tb = record_sensors(s, m, 3, b.path());
  record_sensors(s, m, 4, c.path());
  for (const char* f : {"recording.csv", "recording.json", "pot_static.csv"}) {
    EXPECT_EQ(read_text(a.path() / f), read_text(b.path() / f)) << f;
  }
  EXPECT_EQ(ta.dump(), tb.dump());
  EXPECT_NE(read_text(a.path() / "recording.csv"), read_text(c.path() / "recording.csv"));
  EXPECT_NE(read_text(a.path() / "pot_static.csv"), read_text(c.path() / "pot_static.csv"));
}

TEST(SensorsStage, ANewChannelLeavesTheOthersColumnsUnchanged) {
  TempDir a("new_a"), b("new_b");
  const auto m = motion();
  record_sensors(scene_of("paper_idg500.yaml"), m, 8, a.path());
  record_sensors(scene_of("paper_idg500.yaml", {"sensors.board.gyro.axes.y45.logged=true"}), m, 8,
                 b.path());
  const Csv before = parse_csv(read_text(a.path() / "recording.csv"));
  const Csv after = parse_csv(read_text(b.path() / "recording.csv"));
  ASSERT_EQ(after.header.size(), before.header.size() + 1);
  EXPECT_EQ(after.header[4], "idg500_gyro_y45_V");
  for (std::size_t c = 0; c < before.header.size(); ++c) {
    std::size_t d = 0;
    while (after.header[d] != before.header[c]) ++d;
    for (std::size_t n = 0; n < before.rows.size(); ++n) {
      ASSERT_EQ(before.rows[n][c], after.rows[n][d]) << before.header[c] << " row " << n;
    }
  }
  EXPECT_EQ(read_text(a.path() / "pot_static.csv"), read_text(b.path() / "pot_static.csv"));
}

TEST(SensorsStage, RateDependentErrorsAreInputErrors) {
  TempDir dir("bad");
  const scene::Scene s =
      scene_of("paper_idg300.yaml", {"sensors.board.gyro.axes.y.lpf.corner_Hz=1500"});
  try {
    record_sensors(s, motion(), 1, dir.path());
    FAIL() << "a filter above the internal Nyquist frequency was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sensors.board.gyro.axes.y.lpf.corner_Hz: 1500 Hz is at "
                                          "or above the Nyquist frequency 1000 Hz",
                                          0),
              0u)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "recording.csv"));
}

}  // namespace
}  // namespace gyrorig::app
