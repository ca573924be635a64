// The rig: and trial: readers (scenes/src/rig_yaml.cpp) and the three scene files' physics.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sim/rig_model.hpp"
#include "sections.hpp"
#include "support/scene_error_of.hpp"

namespace gyrorig::scene {
namespace {

struct Read {
  sim::RigSpec rig;
  std::optional<sim::RateTableSpec> table;
  sim::TrialSpec trial;
};

// Reads the rig and trial sections of a document as load_scene() does.
Read read_text(const std::string& text) {
  YamlReader root(YAML::Load(text), "t.yaml", "");
  Read out;
  {
    YamlReader rig = root.child("rig");
    out.rig = read_rig(rig, out.table);
  }
  {
    YamlReader trial = root.child("trial");
    out.trial = read_trial(trial);
  }
  root.finish();
  return out;
}

std::string error_of(const std::string& text) {
  return testing::scene_error_of([&] { read_text(text); });
}

TEST(RigYaml, EmptySectionsGiveTheStructDefaults) {
  const Read r = read_text("rig: {}\ntrial: {}\n");
  const sim::RigSpec d;
  const sim::TrialSpec t;
  EXPECT_EQ(r.rig.arm.length_m, d.arm.length_m);
  EXPECT_EQ(r.rig.arm.density_kg_m3, d.arm.density_kg_m3);
  EXPECT_FALSE(r.rig.arm.mass_kg.has_value());
  EXPECT_EQ(r.rig.bob.mass_kg, d.bob.mass_kg);
  EXPECT_EQ(r.rig.bob.radius_m, d.bob.radius_m);
  EXPECT_EQ(r.rig.bob.distance_m, d.bob.distance_m);
  EXPECT_TRUE(r.rig.bob.shape == sim::Shape::kCylinder);
  EXPECT_TRUE(r.rig.dead_weights.empty());
  EXPECT_EQ(r.rig.imu.board, d.imu.board);
  EXPECT_EQ(r.rig.imu.mounting_rpy_deg, d.imu.mounting_rpy_deg);
  EXPECT_EQ(r.rig.imu.offset_z_m, d.imu.offset_z_m);
  EXPECT_EQ(r.rig.pivot.viscous_Nms_per_rad, d.pivot.viscous_Nms_per_rad);
  EXPECT_EQ(r.rig.pivot.coulomb_Nm, d.pivot.coulomb_Nm);
  EXPECT_EQ(r.rig.pivot.air_drag_Nms2_per_rad2, d.pivot.air_drag_Nms2_per_rad2);
  EXPECT_EQ(r.rig.frame.pivot_height_m, d.frame.pivot_height_m);
  EXPECT_EQ(r.rig.potentiometer_radius_m, d.potentiometer_radius_m);
  EXPECT_EQ(r.rig.environment.gravity_m_s2, d.environment.gravity_m_s2);
  EXPECT_EQ(r.trial.release_deg, t.release_deg);
  EXPECT_EQ(r.trial.rest_s, t.rest_s);
  EXPECT_EQ(r.trial.internal_rate_Hz, t.internal_rate_Hz);
  EXPECT_EQ(r.trial.integrator_accuracy, t.integrator_accuracy);
}

// A document giving every rig: and trial: key. Each test below reads all of it (so an unknown
// or misplaced key anywhere fails them all) and checks one part of what it read.
constexpr const char* kEveryKey = R"(
rig:
  arm: {length_m: 0.61, overhang_m: 0.02, width_m: 0.03, thickness_m: 0.008,
        density_kg_m3: 7850, mass_kg: 0.4, color_rgb: [0.1, 0.2, 0.3]}
  bob: {shape: sphere, radius_m: 0.04, mass_kg: 1.2, distance_m: 0.5, offset_z_m: 0.001,
        color_rgb: [1, 0, 0]}
  dead_weights:
    - {name: w1, shape: brick, size_x_m: 0.01, size_y_m: 0.02, size_z_m: 0.03, mass_kg: 0.2,
       distance_m: 0.55, offset_z_m: -0.01}
    - {shape: cylinder, radius_m: 0.01, length_m: 0.05, axis_along_arm: true, mass_kg: 0.3,
       distance_m: -0.01}
  imu: {board: idg500, distance_m: 0.25, offset_z_m: 0.03, mass_kg: 0.01, size_x_m: 0.02,
        size_y_m: 0.025, size_z_m: 0.002, mounting_rpy_deg: [90, 0, 0], bracket_mass_kg: 0.02,
        bracket_size_x_m: 0.04, bracket_size_y_m: 0.03, bracket_size_z_m: 0.004}
  pivot: {viscous_Nms_per_rad: 0.02, coulomb_Nm: 0.002, air_drag_Nms2_per_rad2: 0.001,
          axle_radius_m: 0.005}
  frame: {pivot_height_m: 0.8, base_size_x_m: 0.5, base_size_y_m: 0.03, base_size_z_m: 0.3,
          post_size_m: 0.04, post_gap_m: 0.1, potentiometer_radius_m: 0.02}
  environment: {gravity_m_s2: 9.80665, tilt_x_deg: 0.5, tilt_z_deg: -0.25}
trial: {release_deg: 30, rest_s: 2, max_duration_s: 90, stop_amplitude_deg: 1,
        post_stop_s: 3, internal_rate_Hz: 4000, integrator_accuracy: 1e-8}
)";

TEST(RigYaml, ReadsEveryArmAndBobKey) {
  const sim::RigSpec s = read_text(kEveryKey).rig;
  EXPECT_EQ(s.arm.length_m, 0.61);
  EXPECT_EQ(s.arm.overhang_m, 0.02);
  EXPECT_EQ(s.arm.width_m, 0.03);
  EXPECT_EQ(s.arm.thickness_m, 0.008);
  EXPECT_EQ(s.arm.density_kg_m3, 7850);
  ASSERT_TRUE(s.arm.mass_kg.has_value());
  EXPECT_EQ(*s.arm.mass_kg, 0.4);
  EXPECT_EQ(s.arm.color_rgb, (std::array<double, 3>{0.1, 0.2, 0.3}));
  EXPECT_TRUE(s.bob.shape == sim::Shape::kSphere);
  EXPECT_EQ(s.bob.radius_m, 0.04);
  EXPECT_EQ(s.bob.mass_kg, 1.2);
  EXPECT_EQ(s.bob.distance_m, 0.5);
  EXPECT_EQ(s.bob.offset_z_m, 0.001);
  EXPECT_EQ(s.bob.color_rgb, (std::array<double, 3>{1, 0, 0}));
}

TEST(RigYaml, ReadsEveryDeadWeightKey) {
  const sim::RigSpec s = read_text(kEveryKey).rig;
  ASSERT_EQ(s.dead_weights.size(), 2u);
  const sim::PartSpec& w1 = s.dead_weights[0];
  EXPECT_EQ(w1.name, "w1");
  EXPECT_TRUE(w1.shape == sim::Shape::kBrick);
  EXPECT_EQ(w1.size_x_m, 0.01);
  EXPECT_EQ(w1.size_y_m, 0.02);
  EXPECT_EQ(w1.size_z_m, 0.03);
  EXPECT_EQ(w1.mass_kg, 0.2);
  EXPECT_EQ(w1.distance_m, 0.55);
  EXPECT_EQ(w1.offset_z_m, -0.01);
  const sim::PartSpec& w2 = s.dead_weights[1];
  EXPECT_EQ(w2.name, "dead_weight_1");
  EXPECT_TRUE(w2.shape == sim::Shape::kCylinder);
  EXPECT_EQ(w2.radius_m, 0.01);
  EXPECT_EQ(w2.length_m, 0.05);
  EXPECT_TRUE(w2.axis_along_arm);
  EXPECT_EQ(w2.distance_m, -0.01);
}

TEST(RigYaml, ReadsEveryImuKey) {
  const sim::RigSpec s = read_text(kEveryKey).rig;
  EXPECT_EQ(s.imu.board, "idg500");
  EXPECT_EQ(s.imu.distance_m, 0.25);
  EXPECT_EQ(s.imu.offset_z_m, 0.03);
  EXPECT_EQ(s.imu.mass_kg, 0.01);
  EXPECT_EQ(s.imu.size_x_m, 0.02);
  EXPECT_EQ(s.imu.size_y_m, 0.025);
  EXPECT_EQ(s.imu.size_z_m, 0.002);
  EXPECT_EQ(s.imu.mounting_rpy_deg, (std::array<double, 3>{90, 0, 0}));
  EXPECT_EQ(s.imu.bracket_mass_kg, 0.02);
  EXPECT_EQ(s.imu.bracket_size_x_m, 0.04);
  EXPECT_EQ(s.imu.bracket_size_y_m, 0.03);
  EXPECT_EQ(s.imu.bracket_size_z_m, 0.004);
}

TEST(RigYaml, ReadsEveryPivotFrameAndEnvironmentKey) {
  const sim::RigSpec s = read_text(kEveryKey).rig;
  EXPECT_EQ(s.pivot.viscous_Nms_per_rad, 0.02);
  EXPECT_EQ(s.pivot.coulomb_Nm, 0.002);
  EXPECT_EQ(s.pivot.air_drag_Nms2_per_rad2, 0.001);
  EXPECT_EQ(s.pivot.axle_radius_m, 0.005);
  EXPECT_EQ(s.frame.pivot_height_m, 0.8);
  EXPECT_EQ(s.frame.base_size_x_m, 0.5);
  EXPECT_EQ(s.frame.base_size_y_m, 0.03);
  EXPECT_EQ(s.frame.base_size_z_m, 0.3);
  EXPECT_EQ(s.frame.post_size_m, 0.04);
  EXPECT_EQ(s.frame.post_gap_m, 0.1);
  EXPECT_EQ(s.potentiometer_radius_m, 0.02);
  EXPECT_EQ(s.environment.gravity_m_s2, 9.80665);
  EXPECT_EQ(s.environment.tilt_x_deg, 0.5);
  EXPECT_EQ(s.environment.tilt_z_deg, -0.25);
}

TEST(RigYaml, ReadsEveryTrialKey) {
  const Read r = read_text(kEveryKey);
  EXPECT_EQ(r.trial.release_deg, 30);
  EXPECT_EQ(r.trial.rest_s, 2);
  EXPECT_EQ(r.trial.max_duration_s, 90);
  EXPECT_EQ(r.trial.stop_amplitude_deg, 1);
  EXPECT_EQ(r.trial.post_stop_s, 3);
  EXPECT_EQ(r.trial.internal_rate_Hz, 4000);
  EXPECT_EQ(r.trial.integrator_accuracy, 1e-8);
}

TEST(RigYaml, ResolvedSectionHoldsEveryValueUsed) {
  YamlReader root(YAML::Load("rig: {bob: {mass_kg: 0.7}}\n"), "t.yaml", "");
  YamlReader rig = root.child("rig");
  std::optional<sim::RateTableSpec> table;
  read_rig(rig, table);
  const YAML::Node out = root.resolved()["rig"];
  EXPECT_EQ(out["bob"]["mass_kg"].as<double>(), 0.7);
  EXPECT_EQ(out["bob"]["radius_m"].as<double>(), sim::default_bob().radius_m);
  EXPECT_EQ(out["pivot"]["viscous_Nms_per_rad"].as<double>(), sim::PivotSpec{}.viscous_Nms_per_rad);
  EXPECT_EQ(out["imu"]["board"].as<std::string>(), "idg300");
}

// Every rejection names the file, the line of the offending key and its full path.
struct Bad {
  const char* yaml;
  const char* message;  // exact
};

const Bad kBadRigs[] = {
    {"rig:\n  arm:\n    lenght_m: 0.5\n",
     "t.yaml:3: rig.arm.lenght_m: unknown key (check the spelling; scenes/README.md lists "
     "every key)"},
    {"rig:\n  pivot:\n    coulomb_Nm: 0.1\n    friction: 2\n",
     "t.yaml:4: rig.pivot.friction: unknown key (check the spelling; scenes/README.md lists "
     "every key)"},
    {"trial:\n  release_deg: -40\n  relase_deg: 3\n",
     "t.yaml:3: trial.relase_deg: unknown key (check the spelling; scenes/README.md lists "
     "every key)"},
    {"rig:\n  bob:\n    mass_kg: heavy\n",
     "t.yaml:3: rig.bob.mass_kg: expected a number, got 'heavy'"},
    {"rig:\n  arm:\n    length_m: [1, 2]\n",
     "t.yaml:3: rig.arm.length_m: expected a single value, not a list or mapping"},
    {"rig:\n  arm:\n    color_rgb: [1, 2]\n",
     "t.yaml:3: rig.arm.color_rgb: expected a list of 3 numbers"},
    {"rig:\n  bob:\n    mass_kg: 0\n",
     "t.yaml:3: rig.bob.mass_kg: value 0 is out of range: must be greater than 1e-09 and at most "
     "10000"},
    {"rig:\n  bob:\n    mass_kg: -0.25\n",
     "t.yaml:3: rig.bob.mass_kg: value -0.25 is out of range: must be greater than 1e-09 and at "
     "most 10000"},
    {"rig:\n  arm:\n    length_m: 0\n",
     "t.yaml:3: rig.arm.length_m: value 0 is out of range: must be greater than 1e-06 and at "
     "most 100"},
    {"rig:\n  arm:\n    width_m: -0.01\n",
     "t.yaml:3: rig.arm.width_m: value -0.01 is out of range: must be greater than 1e-06 and at "
     "most 100"},
    {"rig:\n  imu:\n    mass_kg: 0\n",
     "t.yaml:3: rig.imu.mass_kg: value 0 is out of range: must be greater than 1e-09 and at most "
     "10000"},
    {"rig:\n  arm:\n    mass_kg: .nan\n",
     "t.yaml:3: rig.arm.mass_kg: must be a finite number, got NaN"},
    {"rig:\n  environment:\n    gravity_m_s2: .inf\n",
     "t.yaml:3: rig.environment.gravity_m_s2: must be a finite number, got '.inf'"},
    {"trial:\n  release_deg: -171\n",
     "t.yaml:2: trial.release_deg: value -171 is out of range: must be between -170 and 170"},
    {"trial:\n  release_deg: 170.5\n",
     "t.yaml:2: trial.release_deg: value 170.5 is out of range: must be between -170 and "
     "170"},
    {"trial:\n  integrator_accuracy: 0.1\n",
     "t.yaml:2: trial.integrator_accuracy: value 0.1 is out of range: must "
     "be between 1e-10 and 0.001"},
    {"rig:\n  dead_weights:\n    - name: w\n      radius_m: 0.01\n      length_m: 0.01\n"
     "      distance_m: 0.4\n",
     "t.yaml:3: rig.dead_weights[0].mass_kg: required key is missing"},
    {"rig:\n  dead_weights:\n    - shape: brick\n      size_x_m: 0.01\n      size_y_m: 0.01\n"
     "      mass_kg: 0.1\n      distance_m: 0.4\n",
     "t.yaml:3: rig.dead_weights[0].size_z_m: required key is missing"},
    {"rig:\n  dead_weights:\n    - {radius_m: 0.01, length_m: 0.01, mass_kg: 0.1}\n",
     "t.yaml:3: rig.dead_weights[0].distance_m: required key is missing"},
    {"rig:\n  bob:\n    shape: brick\n    size_x_m: 0.01\n    size_y_m: 0.01\n"
     "    size_z_m: 0.01\n    radius_m: 0.02\n",
     "t.yaml:7: rig.bob.radius_m: not used by shape 'brick'"},
    {"rig:\n  bob:\n    shape: sphere\n    axis_along_arm: true\n",
     "t.yaml:4: rig.bob.axis_along_arm: not used by shape 'sphere'"},
    {"rig:\n  bob:\n    shape: cone\n",
     "t.yaml:3: rig.bob.shape: 'cone' is not one of: cylinder, brick, sphere"},
    {"rig:\n  imu:\n    board: mpu6050\n",
     "t.yaml:3: rig.imu.board: 'mpu6050' is not one of: idg300, idg500"},
    {"rig:\n  dead_weights:\n    - {name: bob, radius_m: 0.01, length_m: 0.01, mass_kg: 0.1,"
     " distance_m: 0.4}\n",
     "t.yaml:3: rig.dead_weights[0].name: 'bob' names another part"},
    {"rig:\n  dead_weights: {mass_kg: 1}\n", "t.yaml:2: rig.dead_weights: expected a list"},
    {"rig:\n  frame:\n    pivot_height_m: 0.4\n",
     "t.yaml:3: rig.frame.pivot_height_m: must exceed rig.arm.length_m (0.5 m) or the arm "
     "hits the base"},
    {"rig:\n  pivot:\n    viscous_Nms_per_rad: -0.01\n",
     "t.yaml:3: rig.pivot.viscous_Nms_per_rad: value -0.01 is out of range: must be "
     "between 0 and 100"},
    {"rig:\n  pivot:\n    coulomb_smoothing_rad_s: 0.01\n",
     "t.yaml:3: rig.pivot.coulomb_smoothing_rad_s: no longer a key: Coulomb friction is exact "
     "stick/slip now, with no smoothing (docs/physics.md); remove it"},
    {"rig:\n  environment:\n    tilt_z_deg: 45\n",
     "t.yaml:3: rig.environment.tilt_z_deg: value 45 is out of range: must be between -30 "
     "and 30"},
    {"rig:\n  arm: 3\n", "t.yaml:2: rig.arm: expected a mapping of keys"},
};

TEST(RigYaml, RejectsBadInputNamingFileLineAndKeyPath) {
  for (const Bad& c : kBadRigs) EXPECT_EQ(error_of(c.yaml), c.message) << c.yaml;
}

// The three scene files: their rig and trial validate, build and swing for one to two
// minutes after the -40 deg release, as the issue asks; the dead weights swing longer.
struct SceneSwing {
  sim::RigConstants constants;
  double swing_s;
};

SceneSwing swing_of(const std::string& file) {
  YamlReader root(YAML::LoadFile(file), file, "");
  YamlReader rig_r = root.child("rig");
  std::optional<sim::RateTableSpec> table;
  const sim::RigSpec rig = read_rig(rig_r, table);
  EXPECT_FALSE(table) << file;
  YamlReader trial_r = root.child("trial");
  const sim::TrialSpec trial = read_trial(trial_r);
  EXPECT_EQ(trial.release_deg, -40.0) << file;
  const sim::RigModel model(rig, trial.release_deg);
  const sim::TruthTrace trace = model.simulate(trial);
  EXPECT_TRUE(trace.stopped_by_amplitude) << file;
  return {model.constants(), trace.stop_t_s - trace.release_t_s};
}

TEST(RigYaml, SceneFilesSwingForOneToTwoMinutes) {
  const std::string dir = GYRORIG_SCENES_DIR;
  const SceneSwing idg300 = swing_of(dir + "/paper_idg300.yaml");
  const SceneSwing idg500 = swing_of(dir + "/paper_idg500.yaml");
  const SceneSwing dead = swing_of(dir + "/paper_dead_weights.yaml");
  const SceneSwing idg300_xr = swing_of(dir + "/paper_idg300_xr.yaml");
  const SceneSwing idg500_xr = swing_of(dir + "/paper_idg500_xr.yaml");
  for (const SceneSwing* s : {&idg300, &idg500, &dead, &idg300_xr, &idg500_xr}) {
    EXPECT_GE(s->swing_s, 60.0);
    EXPECT_LE(s->swing_s, 120.0);
  }
  // Same rig, other board: the same swing to the integrator's accuracy.
  EXPECT_NEAR(idg500.swing_s, idg300.swing_s, 1e-9);
  // Same rig, the square board turned 90 deg about its normal for the XR axis: the same
  // mass properties, so the same swing.
  EXPECT_NEAR(idg300_xr.swing_s, idg300.swing_s, 1e-9);
  EXPECT_NEAR(idg500_xr.swing_s, idg300.swing_s, 1e-9);
  // The paper: dead weights at the end lower zeta and the pendulum swings longer.
  EXPECT_LT(dead.constants.zeta, idg300.constants.zeta);
  EXPECT_GT(dead.swing_s, idg300.swing_s + 10.0);
}

TEST(RigYaml, SceneFilesLoadWholeAndResolve) {
  for (const char* name : {"paper_idg300", "paper_idg500", "paper_idg300_xr", "paper_idg500_xr",
                           "paper_dead_weights"}) {
    const Scene s = load_scene(std::string(GYRORIG_SCENES_DIR) + "/" + name + ".yaml");
    EXPECT_EQ(s.name, name);
    EXPECT_NE(s.resolved_yaml.find("viscous_Nms_per_rad"), std::string::npos);
  }
  EXPECT_EQ(load_scene(default_scene_path()).rig.imu.board, "idg300");
  EXPECT_EQ(load_scene(std::string(GYRORIG_SCENES_DIR) + "/paper_idg500.yaml").rig.imu.board,
            "idg500");
  EXPECT_EQ(load_scene(std::string(GYRORIG_SCENES_DIR) + "/paper_dead_weights.yaml")
                .rig.dead_weights.size(),
            2u);
}

TEST(RigYaml, OverridesReachThePhysics) {
  const Scene s = load_scene(default_scene_path(),
                             {"rig.pivot.viscous_Nms_per_rad=0", "trial.release_deg=-30"});
  EXPECT_EQ(s.rig.pivot.viscous_Nms_per_rad, 0.0);
  EXPECT_EQ(s.trial.release_deg, -30.0);
  EXPECT_THROW(load_scene(default_scene_path(), {"trial.release_deg=-175"}), core::InputError);
}

// Sizes that Simbody cannot hold as inertias (issue 9: a subnormal mass and a 1e200 m bar
// crashed with a SimTK exception about a NaN inertia) are refused by the scene, with the key.
TEST(RigYaml, SizesTheInertiaCannotHoldAreRefused) {
  for (const char* set : {"rig.bob.mass_kg=1e-320", "rig.imu.mass_kg=1e-320",
                          "rig.arm.width_m=1e200", "rig.arm.density_kg_m3=1e300"}) {
    const std::string e = testing::scene_error_of([&] { load_scene(default_scene_path(), {set}); });
    const std::string key = std::string(set).substr(0, std::string(set).find('='));
    EXPECT_NE(e.find(key + ": value"), std::string::npos) << e;
    EXPECT_NE(e.find("is out of range"), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace gyrorig::scene
