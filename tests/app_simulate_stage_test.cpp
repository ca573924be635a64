// gyrorig simulate as a user runs it: files, row alignment, determinism, and every bad-input
// path rejected with exit status 2 and nothing written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "gyrorig/core/units.hpp"
#include "gyrorig/scene/scene.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig {
namespace {

using testing::read_text;
using testing::run_gyrorig;
using testing::TempDir;

std::size_t count_lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

// Short trials keep the suite fast; the physics tests cover long ones.
const std::string kShort = " --set trial.max_duration_s=8 --set trial.rest_s=1";

TEST(Simulate, WritesTruthSceneAndRecordingThatLineUp) {
  TempDir dir("sim");
  const auto r = run_gyrorig("simulate --out " + dir.str() + kShort);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"truth.csv", "truth.json", "scene.yaml", "recording.csv", "recording.json",
                        "pot_static.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  }
  const std::string truth = read_text(dir.path() / "truth.csv");
  EXPECT_EQ(truth.substr(0, truth.find('\n')),
            "t_s,theta_deg,omega_dps,alpha_dps2,imu_wx_dps,imu_wy_dps,imu_wz_dps,imu_fx_m_s2,"
            "imu_fy_m_s2,imu_fz_m_s2");
  const auto j = nlohmann::json::parse(read_text(dir.path() / "truth.json"));
  // 200 Hz logger rate by default: one row per logger sample, t_s = k / 200.
  const double duration = j["duration_s"].get<double>();
  EXPECT_EQ(count_lines(truth) - 1,
            static_cast<std::size_t>(std::floor(duration * 200 + 1e-9)) + 1);
  EXPECT_EQ(count_lines(read_text(dir.path() / "recording.csv")), count_lines(truth));
  EXPECT_DOUBLE_EQ(j["release_t_s"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["release_deg"].get<double>(), -40.0);
  for (const char* k : {"mass_kg", "com_distance_m", "inertia_pivot_kg_m2", "omega_n_rad_s", "zeta",
                        "damped_period_s", "seed", "resolved_scene_yaml"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
}

TEST(Simulate, SceneYamlRepeatsTheRunExactly) {
  TempDir a("sim_a"), b("sim_b");
  ASSERT_EQ(run_gyrorig("simulate --out " + a.str() + kShort +
                        " --seed 7 --set rig.pivot.viscous_Nms_per_rad=0.001")
                .status,
            0);
  const auto scene = (a.path() / "scene.yaml").string();
  const auto r = run_gyrorig("simulate " + scene + " --out " + b.str());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"truth.csv", "recording.csv", "pot_static.csv", "scene.yaml"}) {
    EXPECT_EQ(read_text(a.path() / f), read_text(b.path() / f)) << f;
  }
}

TEST(Simulate, SameSeedIsByteIdenticalAndSeedsDiffer) {
  TempDir a("seed_a"), b("seed_b"), c("seed_c");
  ASSERT_EQ(run_gyrorig("simulate --out " + a.str() + kShort + " --seed 3").status, 0);
  ASSERT_EQ(run_gyrorig("simulate --out " + b.str() + kShort + " --seed 3").status, 0);
  ASSERT_EQ(run_gyrorig("simulate --out " + c.str() + kShort + " --seed 4").status, 0);
  EXPECT_EQ(read_text(a.path() / "recording.csv"), read_text(b.path() / "recording.csv"));
  EXPECT_EQ(read_text(a.path() / "truth.json"), read_text(b.path() / "truth.json"));
  EXPECT_NE(read_text(a.path() / "recording.csv"), read_text(c.path() / "recording.csv"));
  // The physics does not depend on the seed.
  EXPECT_EQ(read_text(a.path() / "truth.csv"), read_text(c.path() / "truth.csv"));
}

TEST(Simulate, TruthRateUpToTheInternalRate) {
  TempDir dir("rate");
  ASSERT_EQ(run_gyrorig("simulate --out " + dir.str() + kShort + " --truth-rate 1000").status, 0);
  const std::string truth = read_text(dir.path() / "truth.csv");
  const auto second = truth.find('\n') + 1;
  const auto third = truth.find('\n', second) + 1;
  EXPECT_EQ(truth.substr(third, truth.find(',', third) - third), "0.001");
  TempDir bad("rate_bad");
  const auto r = run_gyrorig("simulate --out " + bad.str() + "/x" + kShort + " --truth-rate 5000");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--truth-rate"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(bad.path() / "x"));
}

struct BadInput {
  const char* name;
  std::string args;     // appended after "simulate SCENE --out DIR"
  std::string file;     // scene text; empty: the default scene
  std::string message;  // expected in stderr
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class SimulateRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(SimulateRejects, WithExitStatus2AndWritesNothing) {
  const BadInput& c = GetParam();
  TempDir dir("bad");
  std::string scene = scene::default_scene_path();
  if (!c.file.empty()) {
    scene = (dir.path() / "scene.yaml").string();
    std::ofstream(scene) << c.file;
  }
  const auto out = dir.path() / "out";
  const auto r = run_gyrorig("simulate " + scene + " --out " + out.string() + " " + c.args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    BadInputs, SimulateRejects,
    ::testing::Values(
        BadInput{"typo", "--set rig.arm.lenght_m=0.5", "", "rig.arm.lenght_m: unknown key"},
        BadInput{"wrong_type", "--set rig.arm.length_m=long", "",
                 "rig.arm.length_m: expected a number, got 'long'"},
        BadInput{"zero_mass", "--set rig.bob.mass_kg=0", "",
                 "rig.bob.mass_kg: value 0 is out of range"},
        BadInput{"negative_length", "--set rig.arm.length_m=-0.5", "",
                 "rig.arm.length_m: value -0.5 is out of range"},
        BadInput{"nan", "--set rig.bob.mass_kg=.nan", "",
                 "rig.bob.mass_kg: must be a finite number"},
        BadInput{"infinite", "--set rig.arm.length_m=.inf", "",
                 "rig.arm.length_m: must be a finite number"},
        BadInput{"release_too_big", "--set trial.release_deg=171", "",
                 "trial.release_deg: value 171 is out of range"},
        BadInput{"missing_required", "", "seed: 1\n", "scene.name: required key is missing"},
        BadInput{"syntax", "", "scene: {name: x\nseed: [1,\n", "YAML syntax error"},
        BadInput{"typo_in_file", "", "scene: {name: x}\nrig:\n  arm: {lenght_m: 0.5}\n",
                 "scene.yaml:3: rig.arm.lenght_m: unknown key"},
        BadInput{"bad_set", "--set nonsense", "", "expected KEY=VALUE"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(Simulate, HelpExplainsEveryOption) {
  const auto r = run_gyrorig("simulate --help");
  EXPECT_EQ(r.status, 0);
  for (const char* opt : {"--out", "--seed", "--set", "--truth-rate", "--frames"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  }
}

}  // namespace
}  // namespace gyrorig

namespace gyrorig {
namespace {

// truth.json's comparison of the paper's linear model with Simbody, against the closed form
// of where they must part: the pendulum's period grows by theta0^2/16 (relative) over the
// linear one, so over n periods the phase slips by 2 pi n theta0^2/16 and the angle by about
// that times theta0.
TEST(Simulate, SecondOrderModelComparisonMatchesTheAmplitudeLaw) {
  const std::string lossless =
      " --set rig.pivot.viscous_Nms_per_rad=0 --set rig.pivot.coulomb_Nm=0"
      " --set rig.pivot.air_drag_Nms2_per_rad2=0 --set trial.max_duration_s=14"
      " --set trial.rest_s=0.5 --set trial.integrator_accuracy=1e-9";
  TempDir small("model_small"), large("model_large");
  ASSERT_EQ(run_gyrorig("simulate --out " + small.str() + lossless + " --set trial.release_deg=-1")
                .status,
            0);
  ASSERT_EQ(run_gyrorig("simulate --out " + large.str() + lossless + " --set trial.release_deg=-40")
                .status,
            0);
  const auto cmp = [](const TempDir& d) {
    return nlohmann::json::parse(read_text(d.path() / "truth.json"))["second_order_model"];
  };
  const auto expected_slip_deg = [](double theta0_deg) {
    const double th = theta0_deg * core::kPi / 180.0;
    return 2.0 * core::kPi * 10.0 * th * th / 16.0 * theta0_deg;
  };
  const double small_err = cmp(small)["theta_max_error_first_deg"];
  // 1 deg: 0.0012 deg predicted. The factor 2 covers the second-order terms of the slip.
  EXPECT_LT(small_err, 2.0 * expected_slip_deg(1.0));
  EXPECT_GT(small_err, 0.5 * expected_slip_deg(1.0));
  // 40 deg: the slip is a large part of a cycle, so the error is of the order of the
  // amplitude; the linear model is no guide to the phase there.
  EXPECT_GT(cmp(large)["theta_max_error_first_deg"].get<double>(), 10.0);
  EXPECT_TRUE(std::filesystem::exists(large.path() / "fig_model_vs_simbody.png"));
}

}  // namespace
}  // namespace gyrorig
