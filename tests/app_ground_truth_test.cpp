// Validation against ground truth: the paper's scenes simulated in-process, calibrated from
// the recording alone, and compared afterwards with truth.json's as-built sensor section.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/core.h>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fstream>
#include <map>

#include "app_calib_fixtures.hpp"
#include "calibrate_stage.hpp"
#include "commands.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sim/rig_model.hpp"
#include "sensors_stage.hpp"
#include "simulate_stage.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scenes_dir() {
  return fs::path(GYRORIG_TEST_DATA_DIR).parent_path().parent_path() / "scenes";
}

fs::path scratch(const std::string& what) {
  const fs::path d = fs::temp_directory_path() /
                     ("gyrorig_gt_" + what + "_" + std::to_string(static_cast<long>(::getpid())));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Trace {
  scene::Scene scene;
  sensors::MotionTruth motion;
};

// The physics once per scene; each seed below redraws only the sensors (noise, drift, the
// static pot table): the Monte Carlo then costs a recording and a calibration per seed.
const Trace& trace_of(const std::string& file) {
  static std::map<std::string, Trace> cache;
  auto it = cache.find(file);
  if (it == cache.end()) {
    Trace t;
    t.scene = scene::load_scene((scenes_dir() / file).string());
    const sim::RigModel model(t.scene.rig, t.scene.trial.release_deg);
    t.motion = to_motion_truth(model.simulate(t.scene.trial));
    it = cache.emplace(file, std::move(t)).first;
  }
  return it->second;
}

struct Outcome {
  json truth;  // truth.json's sensors section
  json cal;    // calibration.json
};

Outcome record_and_calibrate(const std::string& file, std::uint64_t seed, const fs::path& dir) {
  const Trace& tr = trace_of(file);
  Outcome r;
  r.truth = record_sensors(tr.scene, tr.motion, seed, dir);
  CalibrateOptions o;
  o.method.seed = seed;
  r.cal = calibrate_directory(dir, o, false);
  return r;
}

double value(const json& e) { return e["value"].get<double>(); }
bool covers(const json& e, double truth) {
  return e["ci95"][0].get<double>() <= truth && truth <= e["ci95"][1].get<double>();
}

// What a pendulum can measure: the scale along the pivot axis (misalignment included).
double truth_scale(const json& t) { return t["pivot_scale_V_per_dps"].get<double>(); }

// The straight line a least-squares fit over the swing should find for this gyro, from the
// as-built parameters and the true motion: the sensors model outputs
// S (1 + tc dT) (r + k3 r^3) with r the rate along the sensing vector, and the line through
// r + k3 r^3 against r has slope 1 + k3 <r^4> / <r^2> for a zero-mean swing.
double expected_straight_line(const json& t, const json& board, const sensors::MotionTruth& m,
                              double t0, double t1) {
  const double S = truth_scale(t);
  const double dT =
      board["temperature_C"].get<double>() - board["reference_temperature_C"].get<double>();
  const double fs = t["full_scale_dps"].get<double>();
  const double k3 = 0.01 * t["nonlinearity_pct_fs"].get<double>() / 0.4 / (fs * fs);
  const double c = truth_scale(t) / t["scale_V_per_dps"].get<double>();  // sensing projection
  double s2 = 0.0, s4 = 0.0;
  for (Eigen::Index i = 1; i + 1 < m.t_s.size(); ++i) {
    if (m.t_s(i) < t0 || m.t_s(i) > t1) continue;
    const double r = c * (m.theta_rad(i + 1) - m.theta_rad(i - 1)) / (m.t_s(i + 1) - m.t_s(i - 1)) *
                     180.0 / 3.14159265358979323846;
    s2 += r * r;
    s4 += r * r * r * r;
  }
  return S * (1.0 + 0.01 * t["scale_tc_pct_per_C"].get<double>() * dT) * (1.0 + k3 * s4 / s2);
}

struct Case {
  const char* scene;
  const char* channel;
  double paper_mV_per_dps;  // Table 1
  const char* verdict;
  const char* polarity;
};
const Case kCases[] = {{"paper_idg300.yaml", "idg300_gyro_y", 1.9, "in_spec", "normal"},
                       {"paper_idg500.yaml", "idg500_gyro_y", -0.83, "out_of_spec", "inverted"}};

TEST(GroundTruth, DefaultScenesMatchTheAsBuiltSensorsAndThePaper) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.scene);
    const fs::path dir = scratch("default");
    const Outcome r = record_and_calibrate(c.scene, trace_of(c.scene).scene.seed, dir);
    const json& t = r.truth[c.channel];
    const json& g = r.cal["gyros"][c.channel];
    const json& ls = g["scale_V_per_dps"]["least_squares"];
    EXPECT_NEAR(value(ls), truth_scale(t), 0.005 * std::abs(truth_scale(t)));
    EXPECT_NEAR(value(ls), t["scale_V_per_dps"].get<double>(), 0.005 * std::abs(truth_scale(t)));
    EXPECT_TRUE(covers(ls, truth_scale(t))) << ls.dump();
    // ZB against the zero-rate output at rest (drift included) and the as-built constant.
    EXPECT_NEAR(value(g["zero_bias_V"]), t["rest_zero_rate_V"].get<double>(), 1e-3);
    EXPECT_NEAR(value(g["zero_bias_V"]), t["zero_rate_V"].get<double>(), 1e-3);
    // The paper's Table 1: 1.9 mV/(deg/s) in spec; -0.83, inverted and out of spec (2 % is
    // the rounding of the printed values).
    for (const char* m : {"histogram_mode", "least_squares", "total_least_squares", "integrated"}) {
      EXPECT_NEAR(value(g["scale_V_per_dps"][m]) * 1e3, c.paper_mV_per_dps,
                  0.02 * std::abs(c.paper_mV_per_dps))
          << m;
    }
    EXPECT_EQ(g["verdict"], c.verdict);
    EXPECT_EQ(g["polarity"], c.polarity);
    fs::remove_all(dir);
  }
}

TEST(GroundTruth, MonteCarloOverSeedsOnTheSimulatedRig) {
  // 100 seeds per board: an honest 95 % interval covers 95 +- 2.2 % of them.
  constexpr int kSeeds = 100;
  const char* methods[] = {"histogram_mode", "least_squares", "total_least_squares", "integrated"};
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.scene);
    std::map<std::string, double> s1, s2, se;
    std::map<std::string, int> cov;
    double zb_max = 0.0, line_err = 0.0;
    const fs::path dir = scratch("mc");
    for (int s = 1; s <= kSeeds; ++s) {
      const Outcome r = record_and_calibrate(c.scene, static_cast<std::uint64_t>(s), dir);
      const json& t = r.truth[c.channel];
      const json& g = r.cal["gyros"][c.channel];
      const double k = truth_scale(t);
      for (const char* m : methods) {
        const json& e = g["scale_V_per_dps"][m];
        const double err = value(e) / k - 1.0;
        s1[m] += err;
        s2[m] += err * err;
        se[m] += e["std_error"].get<double>() / std::abs(k);
        cov[m] += covers(e, k);
      }
      const json& sw = r.cal["pendulum"]["swing"];
      line_err +=
          value(g["scale_V_per_dps"]["least_squares"]) /
              expected_straight_line(t, r.truth["board"], trace_of(c.scene).motion,
                                     sw["start_s"].get<double>(), sw["end_s"].get<double>()) -
          1.0;
      zb_max =
          std::max(zb_max, std::abs(value(g["zero_bias_V"]) - t["rest_zero_rate_V"].get<double>()));
    }
    fs::remove_all(dir);
    std::printf("\n%s, %s (%d seeds, physics shared): error against the as-built scale, %%\n",
                c.scene, c.channel, kSeeds);
    std::printf("  %-20s %9s %9s %9s %9s\n", "method", "mean", "sd", "mean SE", "coverage");
    for (const char* m : methods) {
      const double mean = s1[m] / kSeeds, sd = std::sqrt(s2[m] / kSeeds - mean * mean);
      std::printf("  %-20s %+9.4f %9.4f %9.4f %9.2f\n", m, 100 * mean, 100 * sd,
                  100 * se[m] / kSeeds, static_cast<double>(cov[m]) / kSeeds);
    }
    const double sd_ls =
        std::sqrt(s2["least_squares"] / kSeeds - std::pow(s1["least_squares"] / kSeeds, 2));
    std::printf(
        "  LS mean error against the straight line the as-built gyro draws over this swing"
        " (its cubic nonlinearity and temperature coefficient): %+.4f %%; worst |ZB error| "
        "%.4f mV\n",
        100 * line_err / kSeeds, 1e3 * zb_max);
    // Every interval honest: coverage of the as-built scale within [90, 99] %.
    for (const char* m : methods) {
      EXPECT_GE(cov[m], 90) << m;
      EXPECT_LE(cov[m], 99) << m;
    }
    // LS unbiased for what it estimates: within 3 standard errors of the mean of that line.
    EXPECT_LT(std::abs(line_err / kSeeds), 3.0 * sd_ls / std::sqrt(kSeeds));
    EXPECT_LT(zb_max, 1e-3);
  }
}

TEST(GroundTruth, CountsInAnotherLayoutWithTheMappingOptionsGiveTheSameAnswer) {
  const fs::path native = scratch("native"), lab = scratch("lab");
  record_and_calibrate("paper_idg500.yaml", 7, native);
  const json a = json::parse(std::ifstream(native / "calibration.json"));
  test::write_counts_layout(native, lab / "log.csv", {{"idg500_gyro_y_V", "ch2"}});
  fs::copy_file(native / "pot_static.csv", lab / "static.csv");
  const json meta = json::parse(std::ifstream(native / "recording.json"));
  std::vector<std::string> args{
      "gyrorig",
      "calibrate",
      lab.string(),
      "--recording",
      (lab / "log.csv").string(),
      "--pot-static",
      (lab / "static.csv").string(),
      "--time-column",
      "time_ms",
      "--time-unit",
      "ms",
      "--pot-column",
      "ch0",
      "--gyro",
      "idg500_gyro_y=ch2",
      "--units",
      "counts",
      "--adc-bits",
      "12",
      "--adc-vref-V",
      "3.3",
      "--rest",
      fmt::format("{}:{}", meta["rest_periods"][0]["start_s"].get<double>(),
                  meta["rest_periods"][0]["end_s"].get<double>()),
      "--release-s",
      fmt::format("{:.17g}", meta["release_t_s"].get<double>()),
      "--part",
      "IDG-500",
      "--nominal-scale-V-per-dps",
      "0.002",
      "--scale-tolerance-pct",
      "10",
      "--nominal-zero-rate-V",
      "1.35",
      "--seed",
      "7",
      "--no-figures",
      "-q"};
  std::vector<const char*> argv;
  for (const auto& x : args) argv.push_back(x.c_str());
  ASSERT_EQ(run_cli(static_cast<int>(argv.size()), argv.data()), 0);
  const json b = json::parse(std::ifstream(lab / "calibration.json"));
  EXPECT_EQ(b["inputs"]["units"], "counts");
  const json& ga = a["gyros"]["idg500_gyro_y"];
  const json& gb = b["gyros"]["idg500_gyro_y"];
  // The same volts to the last bit (counts * 3.3 / 4096) and the same seed: the same numbers
  // but for rounding in the last digits.
  for (const char* m : {"histogram_mode", "least_squares", "total_least_squares", "integrated"}) {
    for (const char* k : {"value", "std_error"}) {
      EXPECT_NEAR(gb["scale_V_per_dps"][m][k].get<double>(),
                  ga["scale_V_per_dps"][m][k].get<double>(),
                  1e-9 * std::abs(ga["scale_V_per_dps"][m]["value"].get<double>()))
          << m << " " << k;
    }
  }
  EXPECT_NEAR(value(gb["zero_bias_V"]), value(ga["zero_bias_V"]), 1e-12);
  EXPECT_EQ(gb["verdict"], ga["verdict"]);
  EXPECT_EQ(gb["polarity"], ga["polarity"]);
  EXPECT_NEAR(b["pendulum"]["zeta"].get<double>(), a["pendulum"]["zeta"].get<double>(), 1e-12);
  if (!getenv("KEEP")) {
    fs::remove_all(native);
    fs::remove_all(lab);
  }
}

}  // namespace
}  // namespace gyrorig::app
