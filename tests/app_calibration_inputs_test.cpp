#include "gyrorig/pipeline/calibration_inputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <functional>

#include "app_calib_fixtures.hpp"
#include "commands.hpp"

namespace gyrorig::app {
namespace {

using io::InputMapping;
using io::parse_time_window;
using io::read_mapping_file;
using pipeline::load_calibration_inputs;
using pipeline::LoadedInputs;

namespace fs = std::filesystem;

class CalibIo : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::scratch_dir("gyrorig_calib_io");
    native_ = root_ / "native";
    test::write_synthetic_folder(native_, test::paper_pair(), 3);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Rewrites recording.csv line by line through `edit` (line 1 is the header).
  fs::path edited(const std::function<void(long, std::string&)>& edit) {
    const fs::path dir = root_ / "edited";
    fs::create_directories(dir);
    for (const char* f : {"recording.json", "pot_static.csv"}) {
      fs::copy_file(native_ / f, dir / f, fs::copy_options::overwrite_existing);
    }
    std::ifstream in(native_ / "recording.csv");
    std::ofstream out(dir / "recording.csv");
    std::string line;
    for (long n = 1; std::getline(in, line); ++n) {
      edit(n, line);
      if (!line.empty()) out << line << "\n";
    }
    return dir;
  }

  fs::path root_, native_;
};

void expect_input_error(const std::function<void()>& f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    for (const char* p : parts) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << "\n  lacks: " << p;
    }
  }
}

TEST_F(CalibIo, NativeLayoutReadsEveryInput) {
  const LoadedInputs li = load_calibration_inputs(native_, {});
  const auto cols = test::read_columns(native_ / "recording.csv");
  const auto& in = li.input;
  ASSERT_EQ(in.t_s.size(), static_cast<Eigen::Index>(cols.at("t_s").size()));
  EXPECT_EQ(in.t_s(1234), cols.at("t_s")[1234]);
  EXPECT_EQ(in.pot_V(777), cols.at("pot_V")[777]);
  ASSERT_EQ(in.gyros.size(), 2u);  // the accelerometer column is not a gyro to calibrate
  EXPECT_EQ(in.gyros[1].name, "idg500_gyro_y");
  EXPECT_EQ(in.gyros[1].V(4321), cols.at("idg500_gyro_y_V")[4321]);
  EXPECT_EQ(in.gyros[1].datasheet.part, "IDG-500");
  EXPECT_DOUBLE_EQ(in.gyros[1].datasheet.nominal_zero_rate_V, 1.35);
  EXPECT_DOUBLE_EQ(in.gyros[0].datasheet.scale_tolerance_pct, 10.0);
  ASSERT_EQ(in.rest_periods.size(), 1u);
  EXPECT_DOUBLE_EQ(in.rest_periods[0].end_s, 4.9);
  EXPECT_DOUBLE_EQ(*in.release_t_s, 5.0);
  EXPECT_DOUBLE_EQ(in.gyro_lsb_V, 3.3 / 4096.0);
  ASSERT_TRUE(in.pot_static.has_value());
  EXPECT_EQ(in.pot_static->trial.size(), 45u);
  EXPECT_EQ(li.sources.gyro_columns[0], "idg300_gyro_y_V");
}

TEST_F(CalibIo, CountsLayoutThroughAMappingFileGivesTheSameVolts) {
  const fs::path lab = root_ / "lab";
  fs::create_directories(lab);
  test::write_counts_layout(native_, lab / "log.csv",
                            {{"idg300_gyro_y_V", "ch2"}, {"idg500_gyro_y_V", "ch5"}});
  fs::copy_file(native_ / "pot_static.csv", lab / "static.csv");
  std::ofstream(lab / "mapping.json") << R"({
    "recording": "log.csv", "metadata": null, "pot_static": "static.csv",
    "time": {"column": "time_ms", "unit": "ms"}, "pot": {"column": "ch0"},
    "units": "counts", "adc": {"bits": 12, "vref_V": 3.3},
    "gyros": [{"name": "idg300_gyro_y", "column": "ch2", "part": "IDG-300"},
              {"name": "idg500_gyro_y", "column": "ch5", "nominal_zero_rate_V": 1.35}],
    "rest_periods": [{"start_s": 0.0, "end_s": 4.9}], "release_t_s": 5.0,
    "datasheet": {"nominal_scale_V_per_dps": 0.002, "scale_tolerance_pct": 10.0, "nominal_zero_rate_V": 1.5}
  })";
  const LoadedInputs lab_in = load_calibration_inputs(lab, read_mapping_file(lab / "mapping.json"));
  const LoadedInputs nat = load_calibration_inputs(native_, {});
  ASSERT_EQ(lab_in.input.t_s.size(), nat.input.t_s.size());
  // ms stamps of a 200 Hz clock are exact; counts * 3.3 / 4096 is the volts to the last bit.
  EXPECT_LT((lab_in.input.t_s - nat.input.t_s).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((lab_in.input.pot_V - nat.input.pot_V).cwiseAbs().maxCoeff(), 1e-12);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(lab_in.input.gyros[k].name, nat.input.gyros[k].name);
    EXPECT_LT((lab_in.input.gyros[k].V - nat.input.gyros[k].V).cwiseAbs().maxCoeff(), 1e-12);
  }
  EXPECT_EQ(lab_in.input.gyros[0].datasheet.part, "IDG-300");
  EXPECT_DOUBLE_EQ(lab_in.input.gyros[0].datasheet.nominal_zero_rate_V, 1.5);   // the default
  EXPECT_DOUBLE_EQ(lab_in.input.gyros[1].datasheet.nominal_zero_rate_V, 1.35);  // its own
  EXPECT_DOUBLE_EQ(lab_in.input.gyro_lsb_V, 3.3 / 4096.0);
  EXPECT_EQ(lab_in.sources.units, "counts");
}

TEST_F(CalibIo, SampleCountInsteadOfTimeAndPotGivenDirectly) {
  InputMapping m;
  m.time_column = "";
  m.sample_rate_Hz = 200.0;
  m.pot_slope_V_per_deg = 0.011;
  m.pot_offset_V = 1.65;
  const LoadedInputs li = load_calibration_inputs(native_, m);
  EXPECT_DOUBLE_EQ(li.input.t_s(400), 2.0);
  ASSERT_TRUE(li.input.pot_given.has_value());
  EXPECT_FALSE(li.input.pot_static.has_value());
  EXPECT_DOUBLE_EQ(li.input.pot_given->slope_V_per_deg, 0.011);
}

TEST_F(CalibIo, BadRecordingsNameTheFileLineAndColumn) {
  const auto load = [](const fs::path& d) { return [d] { load_calibration_inputs(d, {}); }; };
  expect_input_error(load(edited([](long n, std::string& l) {
                       if (n == 1) l.replace(l.find("pot_V"), 5, "pot_X");
                     })),
                     {"recording.csv", "no column 'pot_V'", "--pot-column"});
  expect_input_error(load(edited([](long n, std::string& l) {
                       if (n == 101) l = "0.49" + l.substr(l.find(','));  // = line 100's time
                     })),
                     {"recording.csv line 101", "duplicated", "time stamps must increase"});
  expect_input_error(load(edited([](long n, std::string& l) {
                       if (n == 201) l = "0.1" + l.substr(l.find(','));
                     })),
                     {"line 201", "non-monotonic"});
  expect_input_error(
      load(edited([](long n, std::string& l) {
        if (n == 3001)
          l = l.substr(0, l.find(',') + 1) + "nan" + l.substr(l.find(',', l.find(',') + 1));
      })),
      {"line 3001", "column 'pot_V'", "'nan' is not a finite number", "repair or delete"});
  expect_input_error(load(edited([](long n, std::string& l) {
                       if (n == 50) l += ",7";
                     })),
                     {"line 50", "fields where the header has"});
  expect_input_error(load(edited([](long n, std::string& l) {
                       if (n >= 4000 && n < 4100) l.clear();  // half a second lost
                     })),
                     {"line 4000", "gap", "uniform sample clock"});  // the edited file's line
}

// Ambiguous names are refused, never resolved by position (issue 9): a header that names a
// column twice, and two gyros under one name.
TEST_F(CalibIo, DuplicateColumnsAndGyroNamesAreRefused) {
  const auto load = [](const fs::path& d) { return [d] { load_calibration_inputs(d, {}); }; };
  expect_input_error(load(edited([](long n, std::string& l) {
                       if (n == 1) l.replace(l.find("idg500_gyro_y_V"), 15, "idg300_gyro_y_V");
                     })),
                     {"recording.csv:1", "column 'idg300_gyro_y_V' appears twice"});
  InputMapping m;
  m.gyros.push_back({"y", "idg300_gyro_y_V", {}, {}, {}, {}, {}});
  m.gyros.push_back({"y", "idg500_gyro_y_V", {}, {}, {}, {}, {}});
  expect_input_error([&] { load_calibration_inputs(native_, m); },
                     {"gyro name 'y' is given twice", "idg300_gyro_y_V", "idg500_gyro_y_V"});
}

TEST_F(CalibIo, ConstantSignalsAndMissingCalibrationInputs) {
  // A gyro stuck at one value.
  const fs::path stuck = root_ / "stuck";
  test::write_synthetic_folder(stuck, test::paper_pair(), 3);
  {
    auto cols = test::read_columns(stuck / "recording.csv");
    std::ofstream f(stuck / "recording.csv");
    f << "t_s,pot_V,idg300_gyro_y_V,idg500_gyro_y_V,board_accel_x_V\n";
    for (std::size_t i = 0; i < cols["t_s"].size(); ++i) {
      f << test::g17(cols["t_s"][i]) << "," << test::g17(cols["pot_V"][i]) << ",1.5,"
        << test::g17(cols["idg500_gyro_y_V"][i]) << ",1.5\n";
    }
  }
  expect_input_error([&] { load_calibration_inputs(stuck, {}); },
                     {"column 'idg300_gyro_y_V'", "constant", "connected"});
  InputMapping m;
  m.pot_column = "board_accel_x_V";
  expect_input_error([&] { load_calibration_inputs(stuck, m); }, {"constant", "never moved"});

  fs::remove(native_ / "pot_static.csv");
  expect_input_error([&] { load_calibration_inputs(native_, {}); },
                     {"pot_static.csv: not found", "--pot-slope-V-per-deg"});
  InputMapping half;
  half.pot_slope_V_per_deg = 0.01;
  expect_input_error([&] { load_calibration_inputs(native_, half); }, {"give both"});
}

TEST_F(CalibIo, WithoutMetadataTheRestAndGyrosMustBeGiven) {
  InputMapping m;
  m.no_recording_json = true;
  expect_input_error([&] { load_calibration_inputs(native_, m); }, {"no gyro channel", "--gyro"});
  m.gyros.push_back({"a", "idg300_gyro_y_V", {}, {}, {}, {}, {}});
  expect_input_error([&] { load_calibration_inputs(native_, m); }, {"no rest period", "--rest"});
  m.rest_periods = std::vector<calib::TimeWindow>{{70.0, 80.0, ""}};
  expect_input_error([&] { load_calibration_inputs(native_, m); },
                     {"holds 0 samples", "inside the recording"});
  m.rest_periods = std::vector<calib::TimeWindow>{parse_time_window("0:4.9")};
  const LoadedInputs li = load_calibration_inputs(native_, m);
  EXPECT_TRUE(std::isnan(li.input.gyros[0].datasheet.nominal_scale_V_per_dps));
  EXPECT_FALSE(li.input.release_t_s.has_value());
  m.units = "counts";
  expect_input_error([&] { load_calibration_inputs(native_, m); }, {"--adc-bits"});
  EXPECT_THROW(parse_time_window("4.9:0"), InputError);
  EXPECT_THROW(parse_time_window("abc"), InputError);
}

TEST_F(CalibIo, MappingFileMistakesAreCaught) {
  std::ofstream(root_ / "typo.json")
      << R"({"recording": "x.csv", "potentiometer": {"column": "a"}})";
  expect_input_error([&] { read_mapping_file(root_ / "typo.json"); },
                     {"unknown key 'potentiometer'"});
  std::ofstream(root_ / "broken.json") << R"({"recording": )";
  expect_input_error([&] { read_mapping_file(root_ / "broken.json"); }, {"not valid JSON"});
  std::ofstream(root_ / "types.json") << R"({"time": {"unit": 5}})";
  expect_input_error([&] { read_mapping_file(root_ / "types.json"); },
                     {"time.unit", "must be a string"});
  std::ofstream(native_ / "recording.json") << "{ not json";
  expect_input_error([&] { load_calibration_inputs(native_, {}); },
                     {"recording.json", "not valid JSON"});
}

}  // namespace
}  // namespace gyrorig::app
