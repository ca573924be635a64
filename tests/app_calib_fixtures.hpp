#pragma once
// Writes a synthetic recording folder in the formats of docs/formats.md (recording.csv,
// recording.json, pot_static.csv), from tests/calib_synthetic.hpp, for the app's calibrate
// tests. Values are written with 17 significant digits so reading them back is exact.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "calib_synthetic.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::app::test {

// A fresh folder for the running test: prefix, process id and test name.
inline std::filesystem::path scratch_dir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "_" + std::to_string(static_cast<long>(::getpid())) + "_" +
                    (info ? info->name() : "none"));
  std::filesystem::remove_all(dir);
  return dir;
}

inline std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline calib::test::SyntheticSpec paper_pair() {
  calib::test::SyntheticSpec s;
  s.gyros.clear();
  calib::test::SyntheticGyro a;
  a.name = "idg300_gyro_y";
  s.gyros.push_back(a);
  calib::test::SyntheticGyro b;
  b.name = "idg500_gyro_y";
  b.kc_V_per_dps = -0.00083;
  b.zb_V = 1.30;
  b.delay_s = 0.004;
  b.sheet = calib::GyroDatasheet{"IDG-500", 0.002, 10.0, 1.35, 500.0};
  s.gyros.push_back(b);
  return s;
}

inline void write_synthetic_folder(const std::filesystem::path& dir,
                                   const calib::test::SyntheticSpec& spec, std::uint64_t seed) {
  std::filesystem::create_directories(dir);
  const auto syn = calib::test::make_synthetic(spec, seed);
  const auto& in = syn.input;
  {
    std::ofstream f(dir / "recording.csv");
    f << "t_s,pot_V";
    for (const auto& g : in.gyros) f << "," << g.name << "_V";
    f << ",board_accel_x_V\n";
    for (Eigen::Index i = 0; i < in.t_s.size(); ++i) {
      f << g17(in.t_s(i)) << "," << g17(in.pot_V(i));
      for (const auto& g : in.gyros) f << "," << g17(g.V(i));
      f << "," << g17(1.5) << "\n";
    }
  }
  {
    nlohmann::json j;
    j["format"] = "gyrorig-recording/1";
    j["sample_rate_Hz"] = spec.fs_Hz;
    j["adc"] = {{"bits", 12},
                {"vref_V", 3.3},
                {"input_min_V", 0.0},
                {"input_max_V", 3.3},
                {"lsb_V", spec.lsb_V}};
    j["release_t_s"] = spec.release_t_s;
    j["rest_periods"] = {
        {{"start_s", 0.0}, {"end_s", spec.rest_end_s}, {"what", "held at the stopper"}}};
    j["channels"] = nlohmann::json::array();
    j["channels"].push_back(
        {{"name", "pot"}, {"column", "pot_V"}, {"unit", "V"}, {"kind", "potentiometer"}});
    for (std::size_t k = 0; k < spec.gyros.size(); ++k) {
      const auto& g = spec.gyros[k];
      j["channels"].push_back({{"name", g.name},
                               {"column", g.name + "_V"},
                               {"unit", "V"},
                               {"kind", "gyro"},
                               {"part", g.sheet.part},
                               {"axis", "y"},
                               {"calibrate", true},
                               {"nominal_scale_V_per_dps", g.sheet.nominal_scale_V_per_dps},
                               {"scale_tolerance_pct", g.sheet.scale_tolerance_pct},
                               {"nominal_zero_rate_V", g.sheet.nominal_zero_rate_V},
                               {"full_scale_dps", g.sheet.full_scale_dps}});
    }
    j["channels"].push_back({{"name", "board_accel_x"},
                             {"column", "board_accel_x_V"},
                             {"unit", "V"},
                             {"kind", "accelerometer"}});
    std::ofstream(dir / "recording.json") << j.dump(2);
  }
  {
    std::ofstream f(dir / "pot_static.csv");
    f << "trial,angle_deg,pot_V,pot_std_V\n";
    const auto& t = *in.pot_static;
    for (std::size_t i = 0; i < t.trial.size(); ++i) {
      f << t.trial[i] << "," << g17(t.angle_deg[i]) << "," << g17(t.pot_V[i]) << ","
        << g17(t.pot_std_V[i]) << "\n";
    }
  }
}

// Reads a recording.csv written as above into columns by name (test-side, independent of
// app/calib_io).
inline std::map<std::string, std::vector<double>> read_columns(const std::filesystem::path& csv) {
  std::ifstream f(csv);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) names.push_back(h);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(f, line)) {
    std::stringstream ls(line);
    std::size_t k = 0;
    for (std::string v; std::getline(ls, v, ','); ++k) cols[names[k]].push_back(std::stod(v));
  }
  return cols;
}

// The paper's IDG-500 trial simulated into `native` and calibrated there (seed 7): the numbers
// a lab's layout of the same recording must give; `lab` made, with the static table copied
// into it as static.csv. Callers stop on HasFatalFailure().
inline void simulate_native_idg500(const std::filesystem::path& native,
                                   const std::filesystem::path& lab) {
  ASSERT_EQ(
      testing::run_gyrorig("simulate " + std::string(GYRORIG_SCENES_DIR) +
                           "/paper_idg500.yaml --no-figures --seed 7 --out " + native.string())
          .status,
      0);
  ASSERT_EQ(
      testing::run_gyrorig("calibrate " + native.string() + " --no-figures -q --seed 7").status, 0);
  std::filesystem::create_directories(lab);
  std::filesystem::copy_file(native / "pot_static.csv", lab / "static.csv");
}

// Calibrating `lab` with the mapping `m` (written as lab/mapping.json) is refused: exit 2,
// `what` in the message, and no calibration.json.
inline void expect_mapping_refused(const std::filesystem::path& lab, const nlohmann::json& m,
                                   const std::string& what) {
  testing::write_text(lab / "mapping.json", m.dump(2));
  const auto r = testing::run_gyrorig("calibrate " + lab.string() + " --mapping " +
                                      (lab / "mapping.json").string() + " --no-figures -q");
  EXPECT_EQ(r.status, 2) << what << ": " << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(lab / "calibration.json"));
}

// The same recording as a real logger might write it: the columns renamed and reordered,
// time in integer milliseconds, values in 12-bit ADC counts (3.3 V reference), a comment
// line on top; no recording.json. `gyro_columns` maps each gyro column to its new name.
inline void write_counts_layout(
    const std::filesystem::path& native_dir, const std::filesystem::path& out_csv,
    const std::vector<std::pair<std::string, std::string>>& gyro_columns) {
  const auto cols = read_columns(native_dir / "recording.csv");
  const double lsb = 3.3 / 4096.0;
  std::ofstream f(out_csv);
  f << "# logger v2, 12-bit ADC, Vref 3.3 V\n";
  f << "time_ms";
  for (auto it = gyro_columns.rbegin(); it != gyro_columns.rend(); ++it) f << "," << it->second;
  f << ",spare,ch0\n";
  const auto& t = cols.at("t_s");
  for (std::size_t i = 0; i < t.size(); ++i) {
    f << std::llround(t[i] * 1000.0);
    for (auto it = gyro_columns.rbegin(); it != gyro_columns.rend(); ++it) {
      f << "," << std::llround(cols.at(it->first)[i] / lsb);
    }
    f << ",0," << std::llround(cols.at("pot_V")[i] / lsb) << "\n";
  }
}

}  // namespace gyrorig::app::test
