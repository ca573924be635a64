// A real rate table's logs calibrated by the mapping alone (issue 21, item 6): one
// whitespace-separated file per commanded rate, no header, the time in ms, the gyro in ADC
// counts or, for a digital gyro, in its own deg/s. The scale factor and bias must match an
// independent computation of the same method (each file's mean over its stable window, then
// the least-squares line) to 1 ppm; bad mappings are refused with exit 2 and nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "app_calib_fixtures.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kVref = 3.3, kBits = 12.0, kSettle = 1.005;
const std::vector<double> kRates{10, -10, 50, -50, 100, -100, 300, -300};

// The gyro's output at a true rate: bias, scale and a cubic bend (deg/s in, V or deg/s out).
double output(double rate_dps, bool digital) {
  return digital ? 0.3 + 1.002 * rate_dps + 2e-7 * rate_dps * rate_dps * rate_dps
                 : 1.5 + 0.002 * rate_dps + 2e-10 * rate_dps * rate_dps * rate_dps;
}

struct Written {
  std::vector<std::vector<double>> t_ms, value;  // per file, as written
};

// 12 s a file at 100 Hz, each file's clock starting somewhere else (a logger restarted per
// step), the sample times 5 ms off the whole seconds so no sample sits on a window's edge.
Written write_logs(const fs::path& dir, bool digital) {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> noise(0.0, digital ? 0.05 : 0.002);
  Written w;
  for (std::size_t k = 0; k < kRates.size(); ++k) {
    std::ofstream f(dir / ("step" + std::to_string(k) + ".txt"));
    f << "# table log: t_ms  temperature_C  gyro\n";
    std::vector<double> ts, vs;
    for (int i = 0; i < 1200; ++i) {
      const double t = 5.0 + 10.0 * i + 7000.0 * static_cast<double>(k);
      double v = output(kRates[k], digital) + noise(rng);
      if (!digital) v = std::round(v / kVref * std::pow(2.0, kBits));  // counts
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.1f\t24.0  %.6f\n", t, v);
      f << buf;
      ts.push_back(t);
      vs.push_back(std::strtod(buf + std::string(buf).rfind(' ') + 1, nullptr));
    }
    w.t_ms.push_back(ts);
    w.value.push_back(vs);
  }
  return w;
}

json mapping(bool digital) {
  json files = json::array();
  for (std::size_t k = 0; k < kRates.size(); ++k)
    files.push_back({{"file", "step" + std::to_string(k) + ".txt"}, {"rate_dps", kRates[k]}});
  json m = {{"format", {{"delimiter", "whitespace"}, {"header", false}}},
            {"time", {{"column", 1}, {"unit", "ms"}}},
            {"gyros", json::array({{{"name", "gyro_z"}, {"column", 3}}})},
            {"rate_table", {{"settle_s", kSettle}, {"files", files}}}};
  if (digital) {
    m["units"] = "dps";
  } else {
    m["units"] = "counts";
    m["adc"] = {{"bits", 12}, {"vref_V", kVref}};
  }
  return m;
}

// The method by hand: each file's mean over [first + settle, last - settle], then the line.
struct Line {
  double scale = 0.0, bias = 0.0;
  double first_step_samples = 0.0;
};

Line independent_line(const Written& w, bool digital) {
  std::vector<double> x, y, count;
  for (std::size_t k = 0; k < w.t_ms.size(); ++k) {
    const auto& t = w.t_ms[k];
    double s = 0.0, n = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] - t.front() < 1e3 * kSettle || t.back() - t[i] < 1e3 * kSettle) continue;
      s += digital ? w.value[k][i] : w.value[k][i] * kVref / std::pow(2.0, kBits);
      n += 1.0;
    }
    x.push_back(kRates[k]);
    y.push_back(s / n);
    count.push_back(n);
  }
  const double n = static_cast<double>(x.size());
  double xm = 0.0, ym = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    xm += x[k] / n;
    ym += y[k] / n;
  }
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - xm) * (y[k] - ym);
    sxx += (x[k] - xm) * (x[k] - xm);
  }
  return {sxy / sxx, ym - sxy / sxx * xm, count.front()};
}

void expect_matches(bool digital) {
  const testing::TempDir dir(digital ? "rate_logs_dps" : "rate_logs_counts");
  const fs::path lab = dir.path() / "lab";
  fs::create_directories(lab);
  const Written w = write_logs(lab, digital);
  testing::write_text(lab / "mapping.json", mapping(digital).dump(2));
  const auto r = testing::run_gyrorig("calibrate " + lab.string() + " --mapping " +
                                      (lab / "mapping.json").string() + " --no-figures -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const json c = json::parse(std::ifstream(lab / "calibration.json"));
  const std::string unit = digital ? "dps" : "V";
  EXPECT_EQ(c["rig"], "rate_table");
  EXPECT_EQ(c["output_unit"], unit);
  const json& g = c["gyros"]["gyro_z"];
  const Line line = independent_line(w, digital);
  const double scale = line.scale, bias = line.bias;
  const double got = g["scale_" + unit + "_per_dps"]["rate_steps"]["value"].get<double>();
  EXPECT_NEAR(got, scale, 1e-6 * std::abs(scale));  // the 1 ppm
  EXPECT_NEAR(g["zero_bias_" + unit]["value"].get<double>(), bias, 1e-6 * std::abs(bias));
  ASSERT_EQ(g["rate_table"]["steps"].size(), kRates.size());
  // Each file is one step, its window the file less two settle margins.
  EXPECT_EQ(g["rate_table"]["steps"][0]["samples"].get<double>(), line.first_step_samples);
}

TEST(CalibrateRateLogs, AdcCountsPerFileMatchAnIndependentLineTo1ppm) { expect_matches(false); }

TEST(CalibrateRateLogs, ADigitalGyrosDegreesPerSecondGiveADimensionlessScale) {
  expect_matches(true);
}

// Position mode: rests at rate 0 and two moves of whole turns, each file its own clock. The
// rests are the noise's scale, not steps; the scale comes back within its uncertainty.
TEST(CalibrateRateLogs, WholeTurnsBetweenRestsGiveTheScaleWithinItsUncertainty) {
  const testing::TempDir dir("rate_logs_turns");
  const fs::path lab = dir.path() / "lab";
  fs::create_directories(lab);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  constexpr double kScale = 1.002, kBias = 0.3;
  // 1 s still, 1 s linear ramp to +-60 deg/s, 11 s held, 1 s ramp down, 1 s still: 720 deg,
  // the kinks on samples, so the logger's samples hold the whole angle.
  const auto rate = [](double t, double sign) {
    const double w = 60.0 * sign;
    if (t <= 1.0 || t >= 14.0) return 0.0;
    if (t < 2.0) return w * (t - 1.0);
    if (t > 13.0) return w * (14.0 - t);
    return w;
  };
  const auto write = [&](const std::string& name, int samples, double sign) {
    std::ofstream f(lab / name);
    for (int i = 0; i < samples; ++i) {
      const double t = 0.01 * i;
      f << 10 * i << " 24.0 " << kBias + kScale * rate(t, sign) + noise(rng) << "\n";
    }
  };
  write("rest0.txt", 500, 0.0);
  write("out.txt", 1501, 1.0);
  write("rest1.txt", 500, 0.0);
  write("back.txt", 1501, -1.0);
  write("rest2.txt", 500, 0.0);
  json m = mapping(true);
  m["rate_table"]["files"] = json::array({{{"file", "rest0.txt"}, {"rate_dps", 0}},
                                          {{"file", "out.txt"}, {"turns", 2}},
                                          {{"file", "rest1.txt"}, {"rate_dps", 0}},
                                          {{"file", "back.txt"}, {"turns", -2}},
                                          {{"file", "rest2.txt"}, {"rate_dps", 0}}});
  testing::write_text(lab / "mapping.json", m.dump(2));
  const auto r = testing::run_gyrorig("calibrate " + lab.string() + " --mapping " +
                                      (lab / "mapping.json").string() + " --no-figures -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const json c = json::parse(std::ifstream(lab / "calibration.json"));
  const json& k = c["gyros"]["gyro_z"]["scale_dps_per_dps"]["turns"];
  const double se = k["std_error"].get<double>();
  EXPECT_GT(se, 0.0);
  // 4 standard errors: a wrong window (a rest taken as a move, a move cut) is off by far more.
  EXPECT_NEAR(k["value"].get<double>(), kScale, 4.0 * se);
  EXPECT_NEAR(c["gyros"]["gyro_z"]["zero_bias_dps"]["value"].get<double>(), kBias, 0.01);
  // Out and back leave no residual: the interval is the rests' white noise, and says so.
  EXPECT_EQ(c["gyros"]["gyro_z"]["rate_table"]["residual_dof"], 0);
  EXPECT_EQ(k["uncertainty"], "white noise at the rests through the integrals");
}

TEST(CalibrateRateLogs,
     RefusesAMissingColumnAShortFileAFileTwiceMixedModesASignMislabelledAndNoGyros) {
  const testing::TempDir dir("rate_logs_bad");
  const fs::path lab = dir.path() / "lab";
  fs::create_directories(lab);
  write_logs(lab, true);
  testing::write_text(lab / "short.txt", "0 24 1.0\n10 24 1.1\n20 24 1.0\n");
  const auto refused = [&](const json& m, const std::string& what) {
    test::expect_mapping_refused(lab, m, what);
  };
  json m = mapping(true);
  m["gyros"][0]["column"] = 5;
  refused(m, "column #5 asked for, but the line has 3 fields");
  m = mapping(true);
  m["rate_table"]["files"][1] = {{"file", "short.txt"}, {"rate_dps", -10}};
  refused(m,
          "short.txt: rate_table.files[1]: the file spans 0.02 s, no longer than its two settle");
  m = mapping(true);
  m["rate_table"]["files"][1]["file"] = "step0.txt";
  refused(m, "mapping.json:");
  refused(m, "rate_table.files[1].file: 'step0.txt' is listed twice");
  m = mapping(true);
  m["rate_table"]["files"][1] = {{"file", "step1.txt"}, {"turns", 2}};
  refused(m, "rate steps and whole turns in one mapping");
  m = mapping(true);
  m["rate_table"]["files"][1] = {{"file", "step1.txt"}, {"turns", 2}, {"rate_dps", 3}};
  refused(m, "give the file's commanded rate_dps or its whole turns, one of the two");
  m = mapping(true);
  m["rate_table"]["files"][3]["rate_dps"] = 50;  // step3.txt was logged at -50 deg/s
  refused(m, "step3.txt: rate_table.files[3]: gyro_z reads -");
  refused(m, "but the file is given as 50 deg/s: the table turned the other way");
  m = mapping(true);
  m.erase("gyros");
  refused(m, "the mapping's gyros: name each gyro's column");
  m = mapping(true);
  m["rate_table"]["files"] = json::array();
  refused(m, "rate_table.files: list the logger's files");
  // The two keys only a digital gyro's pendulum recording reads are refused, not ignored.
  m = mapping(true);
  m["pot"] = {{"units", "V"}};
  refused(m, "(mapping: pot.units): a rate table's logs have no pot");
  m = mapping(true);
  m["datasheet"] = {{"lsb_dps", 0.00875}};
  refused(m, "(mapping: datasheet.lsb_dps): a rate table's step means take their error");
  // A pendulum's recording in a digital gyro's deg/s needs the analog pot's own units
  // (tests/app_calibrate_digital_test.cpp calibrates one).
  m = mapping(true);
  m.erase("rate_table");
  m["recording"] = "step0.txt";
  m["metadata"] = nullptr;
  m["pot"] = {{"column", 2}};
  m["pot_calibration"] = {{"slope_V_per_deg", 0.01}, {"offset_V", 1.0}};
  m["rest_periods"] = json::array({{{"start_s", 0.0}, {"end_s", 2.0}}});
  refused(m, "say its units with --pot-units V or counts (mapping: pot.units)");
}

}  // namespace
}  // namespace gyrorig::app
