// A digital gyro on the pendulum (issue 21, item 6): the gyro logged in its own deg/s beside
// the analog pot. The same simulated swing is written twice: the gyro in V, and in deg/s as a
// digital gyro would report it, (V - a) / b. Every estimate of the second must be the first's
// through that map (Kc / b, (ZB - a) / b, the relative budget unchanged), under keys that say
// dps, never V; and what a digital gyro's recording cannot mean is refused.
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

constexpr double kOffsetV = 1.35, kVPerDps = 0.002;  // the map from V to the gyro's deg/s

void write_digital_log(const fs::path& native, const fs::path& csv) {
  const auto cols = test::read_columns(native / "recording.csv");
  std::ofstream f(csv);
  f << "t_s,pot_V,gyro_y_dps\n";
  const auto& t = cols.at("t_s");
  for (std::size_t i = 0; i < t.size(); ++i) {
    f << test::g17(t[i]) << ',' << test::g17(cols.at("pot_V")[i]) << ','
      << test::g17((cols.at("idg500_gyro_y_V")[i] - kOffsetV) / kVPerDps) << '\n';
  }
}

json digital_mapping(const fs::path& native) {
  const json meta = json::parse(std::ifstream(native / "recording.json"));
  return {
      {"recording", "log.csv"},
      {"metadata", nullptr},
      {"pot_static", "static.csv"},
      {"units", "dps"},
      {"pot", {{"column", "pot_V"}, {"units", "V"}}},
      {"gyros", json::array({{{"name", "idg500_gyro_y"}, {"column", "gyro_y_dps"}}})},
      {"adc", {{"bits", meta["adc"]["bits"]}, {"vref_V", meta["adc"]["vref_V"]}}},
      {"rest_periods", meta["rest_periods"]},
      {"release_t_s", meta["release_t_s"]},
      // The ADC's step through the map: the budget's quantisation line must map too.
      {"datasheet",
       {{"lsb_dps", meta["adc"]["lsb_V"].get<double>() / kVPerDps}, {"scale_tolerance_pct", 10}}}};
}

// Every key under j with a "V" token (a unit a digital gyro's number does not have).
void expect_no_volt_keys(const json& j, const std::string& at) {
  if (j.is_array()) {
    for (const auto& e : j) expect_no_volt_keys(e, at + "[]");
  }
  if (!j.is_object()) return;
  for (const auto& [key, value] : j.items()) {
    const std::string k = "_" + key + "_";
    for (const char* v : {"_V_", "_V2_", "_Vs_"}) {
      EXPECT_EQ(k.find(v), std::string::npos) << at << "." << key;
    }
    if (key == "unit") {
      EXPECT_NE(value, "V") << at;
    }
    expect_no_volt_keys(value, at + "." + key);
  }
}

TEST(CalibrateDigital, ADigitalGyrosDegreesPerSecondGiveTheAnalogNumbersThroughItsScale) {
  const testing::TempDir dir("calibrate_digital");
  const fs::path native = dir.path() / "native", lab = dir.path() / "lab";
  test::simulate_native_idg500(native, lab);
  if (HasFatalFailure()) return;
  write_digital_log(native, lab / "log.csv");
  testing::write_text(lab / "mapping.json", digital_mapping(native).dump(2));
  const auto r = testing::run_gyrorig("calibrate " + lab.string() + " --mapping " +
                                      (lab / "mapping.json").string() + " --seed 7");
  ASSERT_EQ(r.status, 0) << r.err;
  const json a = json::parse(std::ifstream(native / "calibration.json"));
  const json b = json::parse(std::ifstream(lab / "calibration.json"));
  EXPECT_EQ(b["output_unit"], "dps");
  EXPECT_EQ(b["inputs"]["units"], "dps");
  EXPECT_EQ(b["inputs"]["pot_units"], "V");
  EXPECT_FALSE(a.contains("output_unit"));  // an analog gyro's file is as it was
  const json& ga = a["gyros"]["idg500_gyro_y"];
  const json& gb = b["gyros"]["idg500_gyro_y"];
  expect_no_volt_keys(gb, "gyros.idg500_gyro_y");
  // Every estimator is linear in the gyro's output, the bootstrap draws the same resamples
  // (same seed), and the histogram's bins scale with its data: the map is exact up to the
  // rounding of (V - a) / b to 17 digits, 1e-13 measured. The anharmonic fit steps its
  // parameters by fixed amounts (its finite-difference Jacobian too), so its optimiser stops
  // elsewhere inside its tolerance and its Jacobian's truncation error differs: 3.5e-10 of
  // Kc and 3.3e-8 of its standard error measured, bounded at 1e-8 and 1e-6.
  for (const auto& [m, e] : ga["scale_V_per_dps"].items()) {
    for (const char* k : {"value", "std_error"}) {
      const bool value = std::string(k) == "value";
      const double tol = m == "anharmonic" ? (value ? 1e-8 : 1e-6) : 1e-9;
      const double want = e[k].get<double>() / kVPerDps;
      EXPECT_NEAR(gb["scale_dps_per_dps"][m][k].get<double>(), want, tol * std::abs(want))
          << m << "." << k;
    }
  }
  const double zb = (ga["zero_bias_V"]["value"].get<double>() - kOffsetV) / kVPerDps;
  EXPECT_NEAR(gb["zero_bias_dps"]["value"].get<double>(), zb, 1e-9);
  EXPECT_NEAR(gb["zero_bias_dps"]["std_error"].get<double>(),
              ga["zero_bias_V"]["std_error"].get<double>() / kVPerDps, 1e-9);
  EXPECT_NEAR(gb["delay_s"].get<double>(), ga["delay_s"].get<double>(), 1e-12);
  const json& ba = ga["uncertainty_budget"];
  const json& bb = gb["uncertainty_budget"];
  EXPECT_NEAR(bb["combined_pct"].get<double>(), ba["combined_pct"].get<double>(), 1e-9);
  for (std::size_t i = 0; i < ba["lines"].size(); ++i) {
    EXPECT_EQ(bb["lines"][i]["source"], ba["lines"][i]["source"]);
    if (!ba["lines"][i]["contribution_pct"].is_number()) continue;
    EXPECT_NEAR(bb["lines"][i]["contribution_pct"].get<double>(),
                ba["lines"][i]["contribution_pct"].get<double>(), 1e-9)
        << ba["lines"][i]["source"];
  }
  // Its nominal scale is 1 by its definition; this one is 5 % off it, inside 10 %.
  EXPECT_EQ(gb["specification"]["nominal_scale_dps_per_dps"], 1.0);
  EXPECT_EQ(gb["verdict"], ga["verdict"]);
  // The printed table and the figures say the unit.
  EXPECT_NE(r.out.find("Kc in (deg/s)/(deg/s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("zero bias ZB, deg/s"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(lab / "fig5_idg500_gyro_y.png"));
}

TEST(CalibrateDigital, RefusesWhatADigitalGyrosRecordingCannotMean) {
  const testing::TempDir dir("calibrate_digital_bad");
  const fs::path lab = dir.path() / "lab";
  testing::write_text(lab / "log.csv",
                      "t_s,pot_V,gyro_dps\n0,1.0,0.5\n0.01,1.1,2e6\n0.02,1.2,0.4\n");
  const auto refused = [&](const json& m, const std::string& what) {
    test::expect_mapping_refused(lab, m, what);
  };
  const json base = {{"recording", "log.csv"},
                     {"metadata", nullptr},
                     {"units", "dps"},
                     {"pot", {{"column", "pot_V"}, {"units", "V"}}},
                     {"pot_calibration", {{"slope_V_per_deg", 0.01}, {"offset_V", 1.0}}},
                     {"rest_periods", json::array({{{"start_s", 0.0}, {"end_s", 0.02}}})},
                     {"gyros", json::array({{{"name", "g"}, {"column", "gyro_dps"}}})}};
  refused(base, "log.csv:3: gyro_dps: a digital gyro's rate must be finite and within +-1e6");
  json m = base;
  m["pot"].erase("units");
  refused(m, "the pot is analog: say its units with --pot-units V or counts");
  m = base;
  m["units"] = "V";
  refused(m, "--pot-units V (mapping: pot.units): only with --units dps");
  m = base;
  m["pot"].erase("units");
  m["units"] = "V";
  m["datasheet"] = {{"lsb_dps", 0.01}};
  refused(m, "--gyro-lsb-dps (mapping: datasheet.lsb_dps): a digital gyro's step, only with");
  m = base;
  m["datasheet"] = {{"nominal_scale_V_per_dps", 0.002}};
  refused(m, "drop --nominal-scale-V-per-dps and --nominal-zero-rate-V");
  m = base;
  m["gyros"][0]["nominal_zero_rate_V"] = 1.5;
  refused(m, "gyro 'g': drop nominal_scale_V_per_dps and nominal_zero_rate_V");
  m = base;
  m["pot"]["units"] = "dps";
  refused(m, "pot.units");
}

}  // namespace
}  // namespace gyrorig::app
