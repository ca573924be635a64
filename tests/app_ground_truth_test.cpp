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
#include "gyrorig/core/units.hpp"
#include "gyrorig/io/calibration_json.hpp"
#include "gyrorig/pipeline/trial.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sim/rig_model.hpp"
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

// The physics once per scene; each seed below redraws only the sensors (noise, drift, the
// static pot table): the Monte Carlo then costs a recording and a calibration per seed, in
// memory.
pipeline::PhysicsCache& physics_cache() {
  static pipeline::PhysicsCache cache;
  return cache;
}

const scene::Scene& scene_of(const std::string& file) {
  static std::map<std::string, scene::Scene> scenes;
  auto it = scenes.find(file);
  if (it == scenes.end()) {
    it = scenes.emplace(file, scene::load_scene((scenes_dir() / file).string())).first;
  }
  return it->second;
}

pipeline::TrialResult trial_of(const std::string& file, std::uint64_t seed,
                               bool zero_rate_scale = calib::CalibrationOptions{}.zero_rate_scale) {
  pipeline::TrialOptions o;
  o.cache = &physics_cache();
  o.sensor_seed = seed;
  o.calibration.seed = seed;
  o.calibration.zero_rate_scale = zero_rate_scale;
  return pipeline::run_trial(scene_of(file), o);
}

const calib::GyroCalibration& gyro_of(const pipeline::TrialResult& r, const std::string& name) {
  for (const auto& g : r.calibration->gyros) {
    if (g.name == name) return g;
  }
  throw std::logic_error("no gyro " + name);
}

const io::GyroTruth& truth_of(const pipeline::TrialResult& r, const std::string& name) {
  for (const auto& t : r.sensors.gyro_truth) {
    if (t.name == name) return t;
  }
  throw std::logic_error("no truth for " + name);
}

const calib::Estimate& estimate(const calib::GyroCalibration& g, const std::string& method) {
  if (method == "histogram_mode") return g.histogram_mode;
  if (method == "least_squares") return g.least_squares;
  if (method == "total_least_squares") return g.total_least_squares;
  return g.integrated;
}

bool covers(const calib::Estimate& e, double truth) {
  return e.ci95_lo <= truth && truth <= e.ci95_hi;
}

// The straight line a least-squares fit over the swing should find for this gyro, from the
// as-built parameters and the true motion: the sensors model outputs
// S (r + k3 r^3), S at the board's temperature, with r the rate along the sensing vector, and the
// line through r + k3 r^3 against r has slope 1 + k3 <r^4> / <r^2> for a zero-mean swing.
double expected_straight_line(const pipeline::TrialResult& r, const io::GyroTruth& t, double t0,
                              double t1) {
  const auto& b = r.scene.sensors.board;
  const sensors::RateGyro gyro(b, t.index, r.physics->motion.rate_Hz);
  const auto& a = gyro.axis();
  const sensors::MotionTruth& m = r.physics->motion;
  const double S = t.pivot_scale_V_per_dps;  // already at the swing's (constant) temperature
  const double fs = a.full_scale_dps;
  const double k3 = 0.01 * a.nonlinearity_pct_fs / 0.4 / (fs * fs);
  const double c = S / a.scale_V_per_dps;  // sensing projection
  double s2 = 0.0, s4 = 0.0;
  for (Eigen::Index i = 1; i + 1 < m.t_s.size(); ++i) {
    if (m.t_s(i) < t0 || m.t_s(i) > t1) continue;
    const double w = c * (m.theta_rad(i + 1) - m.theta_rad(i - 1)) / (m.t_s(i + 1) - m.t_s(i - 1)) *
                     core::kDegPerRad;
    s2 += w * w;
    s4 += w * w * w * w;
  }
  return S * (1.0 + k3 * s4 / s2);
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
    const pipeline::TrialResult r = trial_of(c.scene, scene_of(c.scene).seed);
    const io::GyroTruth& t = truth_of(r, c.channel);
    const calib::GyroCalibration& g = gyro_of(r, c.channel);
    const double k = t.pivot_scale_V_per_dps;
    const double built =
        sensors::RateGyro(r.scene.sensors.board, t.index, r.physics->motion.rate_Hz)
            .axis()
            .scale_V_per_dps;
    EXPECT_NEAR(g.least_squares.value, k, 0.005 * std::abs(k));
    EXPECT_NEAR(g.least_squares.value, built, 0.005 * std::abs(k));
    EXPECT_TRUE(covers(g.least_squares, k));
    // And not by being wide: the half-width is 0.47 % (IDG-300) and 0.53 % (IDG-500) of |Kc|
    // at the scenes' seeds; 0.8 % is half again the larger, so an SE grown by half fails.
    EXPECT_LT(0.5 * (g.least_squares.ci95_hi - g.least_squares.ci95_lo), 0.008 * std::abs(k));
    // ZB against the zero-rate output at rest (drift included).
    EXPECT_NEAR(g.zero_bias_V.value, t.rest_zero_rate_V, 1e-3);
    // The paper's Table 1: 1.9 mV/(deg/s) in spec; -0.83, inverted and out of spec (2 % is
    // the rounding of the printed values).
    for (const char* m : {"histogram_mode", "least_squares", "total_least_squares", "integrated"}) {
      EXPECT_NEAR(estimate(g, m).value * 1e3, c.paper_mV_per_dps,
                  0.02 * std::abs(c.paper_mV_per_dps))
          << m;
    }
    // The typed comparison says the same as the numbers above.
    const pipeline::ChannelComparison& cmp = *r.comparison->channel(c.channel);
    EXPECT_EQ(core::to_string(cmp.verdict), c.verdict);
    EXPECT_EQ(core::to_string(cmp.polarity), c.polarity);
    EXPECT_DOUBLE_EQ(cmp.method("least_squares")->error_V_per_dps, g.least_squares.value - k);
    EXPECT_EQ(cmp.method("least_squares")->covers, covers(g.least_squares, k));
    EXPECT_DOUBLE_EQ(cmp.zero_bias_error_V, g.zero_bias_V.value - t.rest_zero_rate_V);
  }
}

// A trial calibrated in memory and the same trial written to files and calibrated from them
// give the same calibration.json, byte for byte: one mapping serves both.
TEST(GroundTruth, InMemoryCalibrationIsTheFilesCalibration) {
  const fs::path dir = scratch("same");
  const pipeline::TrialResult r = trial_of("paper_idg500.yaml", 3);
  write_simulation(r, dir, SimulateOptions{.truth_rate_Hz = {}, .frames = {}, .figures = false});
  CalibrateOptions o;
  o.method.seed = 3;
  const json from_files = calibrate_directory(dir, o, false);
  const json in_memory = io::calibration_json(r.inputs->sources, *r.calibration, o.method);
  json a = from_files;
  a.erase("figures");
  EXPECT_EQ(a.dump(2), in_memory.dump(2));
  fs::remove_all(dir);
}

// Each method's errors against the as-built scale over 100 seeds of a board, and least
// squares' against the straight line the as-built gyro draws over each swing.
struct OverSeeds {
  static constexpr int kSeeds = 100;  // an honest 95 % interval covers 95 +- 2.2 % of them
  std::map<std::string, double> s1, s2, se;
  std::map<std::string, int> cov;
  double zb_max = 0.0, line_err = 0.0;
  double mean(const std::string& m) const { return s1.at(m) / kSeeds; }
  double sd(const std::string& m) const { return std::sqrt(s2.at(m) / kSeeds - mean(m) * mean(m)); }
};

constexpr const char* kMethods[] = {"histogram_mode", "least_squares", "total_least_squares",
                                    "integrated"};

OverSeeds over_seeds(const Case& c, bool zero_rate_scale) {
  OverSeeds o;
  for (int s = 1; s <= OverSeeds::kSeeds; ++s) {
    const pipeline::TrialResult r =
        trial_of(c.scene, static_cast<std::uint64_t>(s), zero_rate_scale);
    const io::GyroTruth& t = truth_of(r, c.channel);
    const calib::GyroCalibration& g = gyro_of(r, c.channel);
    const double k = t.pivot_scale_V_per_dps;
    for (const char* m : kMethods) {
      const calib::Estimate& e = estimate(g, m);
      const double err = e.value / k - 1.0;
      o.s1[m] += err;
      o.s2[m] += err * err;
      o.se[m] += e.std_error / std::abs(k);
      o.cov[m] += covers(e, k);
    }
    const auto& cal = *r.calibration;
    o.line_err += g.least_squares.value / expected_straight_line(r, t, cal.t_s(cal.swing_begin),
                                                                 cal.t_s(cal.swing_end - 1)) -
                  1.0;
    o.zb_max = std::max(o.zb_max, std::abs(g.zero_bias_V.value - t.rest_zero_rate_V));
  }
  std::printf("\n%s, %s (%d seeds, physics shared, %s): error against the as-built scale, %%\n",
              c.scene, c.channel, OverSeeds::kSeeds,
              zero_rate_scale ? "Kc at zero rate" : "the line's slope");
  std::printf("  %-20s %9s %9s %9s %9s\n", "method", "mean", "sd", "mean SE", "coverage");
  for (const char* m : kMethods) {
    std::printf("  %-20s %+9.4f %9.4f %9.4f %9.2f\n", m, 100 * o.mean(m), 100 * o.sd(m),
                100 * o.se.at(m) / OverSeeds::kSeeds,
                static_cast<double>(o.cov.at(m)) / OverSeeds::kSeeds);
  }
  std::printf(
      "  LS mean error against the straight line the as-built gyro draws over this swing"
      " (its cubic nonlinearity): %+.4f %%; worst |ZB error| %.4f mV\n",
      100 * o.line_err / OverSeeds::kSeeds, 1e3 * o.zb_max);
  return o;
}

TEST(GroundTruth, MonteCarloOverSeedsOnTheSimulatedRig) {
  const double root_n = std::sqrt(static_cast<double>(OverSeeds::kSeeds));
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.scene);
    // The line's slope (--line-slope): every interval honest for the as-built scale, coverage
    // within [90, 99] %, and least squares unbiased for what it estimates, the line: within 3
    // standard errors of the mean of it.
    const OverSeeds line = over_seeds(c, false);
    for (const char* m : kMethods) {
      EXPECT_GE(line.cov.at(m), 90) << m;
      EXPECT_LE(line.cov.at(m), 99) << m;
    }
    EXPECT_LT(std::abs(line.line_err / OverSeeds::kSeeds), 3.0 * line.sd("least_squares") / root_n);
    EXPECT_LT(line.zb_max, 1e-3);
    // The default, Kc at zero rate: least squares and Deming unbiased for the as-built scale
    // and their intervals honest, [90, 99] %. The histogram's and the integrated form's are
    // wide here (mean SE 0.41 and 0.18 % against sds of 0.29 and 0.165 % on the IDG-500,
    // 100 of 100 covered; docs/calibrate.md), so they are held to covering at least 90.
    const OverSeeds zero_rate = over_seeds(c, true);
    for (const char* m : kMethods) EXPECT_GE(zero_rate.cov.at(m), 90) << m;
    for (const char* m : {"least_squares", "total_least_squares"}) {
      EXPECT_LE(zero_rate.cov.at(m), 99) << m;
      EXPECT_LT(std::abs(zero_rate.mean(m)), 3.0 * zero_rate.sd(m) / root_n) << m;
    }
  }
  // One simulation per board, whatever the number of seeds and calibrations.
  EXPECT_LE(physics_cache().simulations(), 2u);
}

TEST(GroundTruth, CountsInAnotherLayoutWithTheMappingOptionsGiveTheSameAnswer) {
  const fs::path native = scratch("native"), lab = scratch("lab");
  write_simulation(trial_of("paper_idg500.yaml", 7), native,
                   SimulateOptions{.truth_rate_Hz = {}, .frames = {}, .figures = false});
  CalibrateOptions o;
  o.method.seed = 7;
  calibrate_directory(native, o, false);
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
  EXPECT_NEAR(gb["zero_bias_V"]["value"].get<double>(), ga["zero_bias_V"]["value"].get<double>(),
              1e-12);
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
