// Messages that named the wrong thing, or said too little, now say what is wrong and where
// (issue 9): an unknown command, a gyro read from the time or pot column, a wrong time unit,
// a non-UTF-8 gyro name (a JSON exception, exit 1), the pot line given half, counts without
// an ADC given through the mapping file.
#include <gtest/gtest.h>

#include <fstream>

#include "app_calib_fixtures.hpp"
#include "app_run_cli.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;

test::CliOutcome gyrorig(const std::vector<std::string>& words) {
  return test::run_cli_captured(words);
}

void expect_says(const std::vector<std::string>& words, const std::string& says) {
  const test::CliOutcome o = gyrorig(words);
  EXPECT_EQ(o.status, 2) << ::testing::PrintToString(words) << "\n" << o.err;
  EXPECT_NE(o.err.find(says), std::string::npos) << o.err << "\n  lacks: " << says;
}

TEST(ClearMessages, AnUnknownCommandIsNamedWithTheCommands) {
  // CLI11 said "A subcommand is required".
  expect_says({"simulat", "--out", "x"},
              "gyrorig: error: unknown command 'simulat'; commands: simulate, calibrate, render, "
              "run");
}

class ClearCalibrateMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("gyrorig_clear");
    test::write_synthetic_folder(dir_, test::paper_pair(), 7);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> calibrate(std::vector<std::string> args) const {
    std::vector<std::string> w{"calibrate", dir_.string(), "--no-figures", "-q"};
    w.insert(w.end(), args.begin(), args.end());
    return w;
  }
  fs::path dir_;
};

TEST_F(ClearCalibrateMessages, AGyroCannotBeTheTimeOrThePotColumn) {
  // Both calibrated with exit 0 before.
  expect_says(calibrate({"--gyro", "a=t_s"}), "gyro 'a': column 't_s' is the time column");
  expect_says(calibrate({"--gyro", "a=pot_V"}),
              "gyro 'a': column 'pot_V' is the potentiometer column");
}

TEST_F(ClearCalibrateMessages, AWrongTimeUnitIsNamed) {
  // It said the signal was too short for the ZPLP's 181271 taps.
  expect_says(calibrate({"--time-unit", "ms"}),
              "column 't_s': its time steps in ms give 200000 samples per second");
  expect_says(calibrate({"--time-unit", "ms"}), "is the time unit right");
}

TEST_F(ClearCalibrateMessages, ANonUtf8GyroNameIsRefusedBeforeTheJsonWriter) {
  expect_says(calibrate({"--gyro", "g\xFF=idg300_gyro_y_V"}),
              "gyro name 'g\xFF': byte 0xFF at offset 1 is not UTF-8");
  EXPECT_FALSE(fs::exists(dir_ / "calibration.json"));
}

TEST_F(ClearCalibrateMessages, MappingFileValuesAreNotBlamedOnOptions) {
  std::ofstream(dir_ / "map.json") << R"({"pot_calibration": {"slope_V_per_deg": 0.03}})";
  expect_says(calibrate({"--mapping", (dir_ / "map.json").string()}),
              "the mapping file's pot_calibration slope_V_per_deg and offset_V");
  std::ofstream(dir_ / "map.json") << R"({"units": "counts"})";
  expect_says(calibrate({"--mapping", (dir_ / "map.json").string(), "--no-metadata", "--gyro",
                         "a=idg300_gyro_y_V", "--rest", "0:4"}),
              "units counts needs the ADC: give --adc-bits N and --adc-vref-V V (or adc bits and "
              "vref_V in the mapping file or recording.json)");
}

TEST_F(ClearCalibrateMessages, OutMustBeAFileInAFolderThatExists) {
  // Both failed in the writer with exit status 1 ("cannot write ....tmp.PID").
  expect_says(calibrate({"--out", (dir_ / "missing" / "c.json").string()}),
              "--out: the folder '" + (dir_ / "missing").string() + "' does not exist");
  expect_says(calibrate({"--out", dir_.string()}), "is a folder; give a file name in it");
}

TEST_F(ClearCalibrateMessages, OverlappingRestPeriodsAreRefused) {
  // Their common samples would count twice in ZB.
  expect_says(calibrate({"--rest", "0:4", "--rest", "3:4.5"}),
              "rest periods 0:4 and 3:4.5 s overlap");
}

TEST_F(ClearCalibrateMessages, APlusSignedNumberIsANumber) {
  // Some loggers write +1.5; from_chars alone refused it as "not a finite number".
  const fs::path csv = dir_ / "recording.csv";
  std::ifstream in(csv);
  std::string text, line;
  for (long n = 1; std::getline(in, line); ++n) {
    if (n > 1) line.insert(line.find(',') + 1, "+");
    text += line + "\n";
  }
  in.close();
  std::ofstream(csv) << text;
  const test::CliOutcome o = gyrorig(calibrate({}));
  EXPECT_EQ(o.status, 0) << o.err;
}

}  // namespace
}  // namespace gyrorig::app
