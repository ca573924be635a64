// A logger's text in another layout (issue 21, item 6): whitespace-separated, no header, the
// time counted in ticks of a stated period, the columns by position. Calibrated with a mapping
// file alone it gives the numbers the native recording.csv gives; a tick without ticks, ticks
// without a tick, a gyro by position without a name and a position past the line are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app_calib_fixtures.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// recording.csv rewritten as a logger's .dat: ticks of 0.5 ms, the pot, a spare column, the
// gyro, split by spaces and tabs, with a comment and no header.
void write_dat(const fs::path& native, const fs::path& dat) {
  const auto cols = test::read_columns(native / "recording.csv");
  std::ofstream f(dat);
  f << "# logger v3: tick 0.5 ms; pot, spare, gyro y\n";
  const auto& t = cols.at("t_s");
  char buf[128];
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%lld \t%.17g  0\t%.17g\n", std::llround(t[i] / 0.5e-3),
                  cols.at("pot_V")[i], cols.at("idg500_gyro_y_V")[i]);
    f << buf;
  }
}

json mapping_for(const fs::path& native) {
  const json meta = json::parse(std::ifstream(native / "recording.json"));
  return {{"recording", "log.dat"},
          {"metadata", nullptr},
          {"pot_static", "static.csv"},
          {"format", {{"delimiter", "whitespace"}, {"header", false}}},
          {"time", {{"column", 1}, {"unit", "ticks"}, {"tick_s", 0.5e-3}}},
          {"pot", {{"column", 2}}},
          {"gyros", json::array({{{"name", "idg500_gyro_y"}, {"column", 4}}})},
          // The ADC's step sets the floor of the noise the Deming line weighs by.
          {"adc", {{"bits", meta["adc"]["bits"]}, {"vref_V", meta["adc"]["vref_V"]}}},
          {"rest_periods", meta["rest_periods"]},
          {"release_t_s", meta["release_t_s"]},
          {"datasheet",
           {{"part", "IDG-500"},
            {"nominal_scale_V_per_dps", 0.002},
            {"scale_tolerance_pct", 10},
            {"nominal_zero_rate_V", 1.35}}}};
}

TEST(CalibrateLayout, AHeaderlessWhitespaceLogInTicksGivesTheNativeNumbers) {
  const testing::TempDir dir("calibrate_layout");
  const fs::path native = dir.path() / "native", lab = dir.path() / "lab";
  test::simulate_native_idg500(native, lab);
  if (HasFatalFailure()) return;
  write_dat(native, lab / "log.dat");
  testing::write_text(lab / "mapping.json", mapping_for(native).dump(2));
  const auto r =
      testing::run_gyrorig("calibrate " + lab.string() + " --mapping " +
                           (lab / "mapping.json").string() + " --no-figures -q --seed 7");
  ASSERT_EQ(r.status, 0) << r.err;
  const json a = json::parse(std::ifstream(native / "calibration.json"));
  const json b = json::parse(std::ifstream(lab / "calibration.json"));
  const json& ga = a["gyros"]["idg500_gyro_y"];
  const json& gb = b["gyros"]["idg500_gyro_y"];
  // The same volts to the last bit; the times are ticks x 0.5 ms, within an ulp of k / 200 s.
  for (const char* m : {"histogram_mode", "least_squares", "total_least_squares", "integrated"}) {
    EXPECT_NEAR(gb["scale_V_per_dps"][m]["value"].get<double>(),
                ga["scale_V_per_dps"][m]["value"].get<double>(),
                1e-9 * std::abs(ga["scale_V_per_dps"][m]["value"].get<double>()))
        << m;
  }
  EXPECT_NEAR(gb["zero_bias_V"]["value"].get<double>(), ga["zero_bias_V"]["value"].get<double>(),
              1e-12);
  EXPECT_EQ(gb["verdict"], ga["verdict"]);
  // The same layout from the command line: the same calibration.json.
  json rest = mapping_for(native);
  for (const char* k : {"format", "time", "pot", "gyros"}) rest.erase(k);
  testing::write_text(lab / "rest.json", rest.dump(2));
  const auto cli = testing::run_gyrorig(
      "calibrate " + lab.string() + " --mapping " + (lab / "rest.json").string() + " --out " +
      (lab / "cli.json").string() +
      " --delimiter whitespace --no-header --time-column '#1' --time-unit ticks --tick-s 0.0005"
      " --pot-column '#2' --gyro 'idg500_gyro_y=#4' --no-figures -q --seed 7");
  ASSERT_EQ(cli.status, 0) << cli.err;
  json c = json::parse(std::ifstream(lab / "cli.json"));
  json d = b;
  for (json* x : {&c, &d}) x->erase("inputs");  // names the files and options, which differ
  EXPECT_EQ(c["gyros"].dump(), d["gyros"].dump());
}

TEST(CalibrateLayout, RefusesTicksWithoutATickAGyroByPositionWithoutANameAndAPastColumn) {
  const testing::TempDir dir("calibrate_layout_bad");
  const fs::path lab = dir.path() / "lab";
  testing::write_text(lab / "log.dat", "0 1.0 0 1.5\n1 1.1 0 1.6\n2 1.2 0 1.4\n");
  const auto refused = [&](const json& m, const std::string& what) {
    test::expect_mapping_refused(lab, m, what);
  };
  json m = {{"recording", "log.dat"},
            {"metadata", nullptr},
            {"format", {{"delimiter", "whitespace"}, {"header", false}}},
            {"time", {{"column", 1}, {"unit", "ticks"}}},
            {"pot", {{"column", 2}}},
            {"pot_calibration", {{"slope_V_per_deg", 0.01}, {"offset_V", 1.0}}},
            {"gyros", json::array({{{"name", "g"}, {"column", 4}}})}};
  refused(m, "--time-unit ticks: give the logger's tick with --tick-s");
  m["time"] = {{"column", 1}, {"unit", "ms"}, {"tick_s", 0.001}};
  refused(m, "the time column is in ms, not in ticks");
  m["time"] = {{"column", 1}, {"unit", "ticks"}, {"tick_s", 0.001}};
  m["gyros"] = json::array({{{"column", 4}}});
  refused(m, "a gyro given by its column's position needs a name");
  m["gyros"] = json::array({{{"name", "g"}, {"column", 7}}});
  refused(m, "column #7 asked for, but the line has 4 fields");
  m["gyros"] = json::array({{{"name", "g"}, {"column", "gyro_V"}}});
  refused(m, "no header line to find column");
  m["format"] = {{"delimiter", "tab"}};
  refused(m, "format.delimiter");
}

}  // namespace
}  // namespace gyrorig::app
