// The design file: what it reads, and each bad input refused with the file, line and key.
#include "gyrorig/design/design_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gyrorig/core/error.hpp"
#include "gyrorig/scene/scene.hpp"

namespace gyrorig::design {
namespace {

std::filesystem::path scenes_dir() {
  return std::filesystem::path(scene::default_scene_path()).parent_path();
}

const std::string kHead = "design: {name: t}\nbase: paper_idg300.yaml\n";
const std::string kVariables =
    "variables:\n"
    "  trial.release_deg: {min: -60, max: -20, step: 5}\n"
    "  sensors.pot_static.trials: {min: 3, max: 20, integer: true}\n"
    "  calibrate.zero_rate_scale: {choices: [false, true]}\n";
const std::string kTail =
    "objective: {minimize: expected_rms_error_pct}\n"
    "search:\n"
    "  global: {algorithm: GN_DIRECT_L, evaluations: 10}\n"
    "  local: {algorithm: LN_BOBYQA, evaluations: 5}\n";

DesignSpec read(const std::string& text) { return read_design_text(text, "d.yaml", scenes_dir()); }

// The error's text, or "" when the file is read.
std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DesignFile, ReadsVariablesConstraintsObjectiveAndSearch) {
  const DesignSpec s =
      read(kHead + "seed: 7\nset:\n  calibrate.bootstrap_replicates: 50\n" + kVariables +
           "constraints:\n  swing_s: {max: 120}\n" + kTail + "confirm: {top: 2, seeds: 30}\n");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.channel, "idg300_gyro_y");
  ASSERT_EQ(s.fixed.size(), 1u);
  EXPECT_EQ(s.fixed[0].value, "50");
  ASSERT_EQ(s.variables.size(), 3u);
  EXPECT_EQ(s.variables[0].kind, VariableKind::kStepped);
  EXPECT_EQ(s.variables[0].step, 5.0);
  EXPECT_EQ(s.variables[0].line, 7);
  EXPECT_EQ(s.variables[1].step, 1.0);
  EXPECT_EQ(s.variables[2].kind, VariableKind::kChoice);
  EXPECT_EQ(s.variables[2].max, 1.0);
  ASSERT_EQ(s.constraints.size(), 1u);
  EXPECT_EQ(s.constraints[0].quantity, Quantity::kSwingS);
  EXPECT_EQ(*s.constraints[0].max, 120.0);
  EXPECT_EQ(s.objective.quantity, Quantity::kExpectedRmsErrorPct);
  EXPECT_EQ(s.global.name, "GN_DIRECT_L");
  EXPECT_EQ(s.local.evaluations, 5);
  EXPECT_EQ(s.top, 2u);
  EXPECT_EQ(s.seeds, 30u);
}

TEST(DesignFile, TheShippedDesignsRead) {
  const DesignSpec s = read_design_file((scenes_dir() / "designs" / "paper_pot.yaml").string());
  EXPECT_EQ(s.name, "paper_pot");
  EXPECT_EQ(s.variables.size(), 3u);
  ASSERT_EQ(s.constraints.size(), 4u);
  EXPECT_EQ(s.constraints[3].quantity, Quantity::kSwingBeyondTableDeg);
  EXPECT_EQ(s.seeds, 100u);
  const DesignSpec e = read_design_file((scenes_dir() / "designs" / "encoder.yaml").string());
  EXPECT_EQ(e.name, "encoder");
  EXPECT_TRUE(e.encoder_reference);
  EXPECT_EQ(e.variables.size(), 6u);
  EXPECT_EQ(e.variables[1].choices, (std::vector<std::string>{"500", "1000", "2500", "5000"}));
  EXPECT_EQ(e.variables[3].key, "sensors.encoder.read_heads");
  EXPECT_EQ(e.variables[3].choices, (std::vector<std::string>{"1", "2"}));
}

TEST(DesignFile, TheSeedDefaultsToTheBaseScenes) {
  EXPECT_EQ(read(kHead + kVariables + kTail).seed,
            scene::load_scene(scene::default_scene_path()).seed);
}

TEST(DesignFile, SnapsOntoEachVariablesValues) {
  const DesignSpec s = read(kHead + kVariables + kTail);
  EXPECT_EQ(s.variables[0].text_of(-38.4), "-40");  // steps of 5 from -60
  EXPECT_EQ(s.variables[0].text_of(-99.0), "-60");  // clamped
  EXPECT_EQ(s.variables[1].text_of(7.5), "8");
  EXPECT_EQ(s.variables[2].text_of(0.6), "true");
  EXPECT_EQ(s.variables[2].text_of(0.4), "false");
}

TEST(DesignFile, RefusesEmptyBoundsNamingTheLineAndKey) {
  const std::string e =
      error_of(kHead + "variables:\n  trial.release_deg: {min: -20, max: -20}\n" + kTail);
  EXPECT_NE(e.find("d.yaml:4: variables.trial.release_deg: the bounds are empty"),
            std::string::npos)
      << e;
}

TEST(DesignFile, RefusesBoundsOutsideTheKeysRange) {
  // The scene takes 1 ... 1000 passes of the static table.
  const std::string e = error_of(
      kHead + "variables:\n  sensors.pot_static.trials: {min: 0, max: 5, integer: true}\n" + kTail);
  EXPECT_NE(e.find("d.yaml:4: variables.sensors.pot_static.trials: at 0:"), std::string::npos) << e;
  const std::string c =
      error_of(kHead + "variables:\n  calibrate.cutoff_Hz: {min: -1, max: 5}\n" + kTail);
  EXPECT_NE(c.find("d.yaml:4: variables.calibrate.cutoff_Hz: at -1:"), std::string::npos) << c;
}

TEST(DesignFile, RefusesAKeyTheSceneDoesNotHave) {
  const std::string e =
      error_of(kHead + "variables:\n  rig.bob.colour: {min: 0, max: 1}\n" + kTail);
  EXPECT_NE(e.find("d.yaml:4: variables.rig.bob.colour:"), std::string::npos) << e;
}

TEST(DesignFile, RefusesAConstraintOrObjectiveNamingNothingTheModelComputes) {
  const std::string c =
      error_of(kHead + kVariables + "constraints:\n  swing_minutes: {max: 2}\n" + kTail);
  EXPECT_NE(c.find("d.yaml:8: constraints.swing_minutes: 'swing_minutes' names nothing the model "
                   "computes"),
            std::string::npos)
      << c;
  const std::string o =
      error_of(kHead + kVariables + "objective: {minimize: kc_error}\nsearch: {}\n");
  EXPECT_NE(o.find("d.yaml:7: objective.minimize: 'kc_error' names nothing"), std::string::npos)
      << o;
  const std::string q = error_of(kHead + kVariables + "objective: {minimize: swing_s}\n");
  EXPECT_NE(q.find("objective.minimize: the objective is Kc's uncertainty"), std::string::npos)
      << q;
}

TEST(DesignFile, ReadsTwoObjectivesForTheirFront) {
  const DesignSpec s = read(kHead + kVariables +
                            "objective:\n  minimize: [expected_rms_error_pct, time_on_rig_s]\n"
                            "  front_points: 4\n" +
                            kTail.substr(kTail.find("search:")));
  EXPECT_EQ(s.objective.quantity, Quantity::kExpectedRmsErrorPct);
  ASSERT_TRUE(s.objective.second.has_value());
  EXPECT_EQ(*s.objective.second, Quantity::kTimeOnRigS);
  EXPECT_EQ(s.objective.front_points, 4u);
  EXPECT_EQ(s.objective.line, 8);
  // Any two quantities, the default five points.
  const DesignSpec t = read(kHead + kVariables + "objective: {minimize: [swing_s, arm_mass_kg]}\n" +
                            kTail.substr(kTail.find("search:")));
  EXPECT_EQ(t.objective.quantity, Quantity::kSwingS);
  EXPECT_EQ(t.objective.front_points, 5u);
  EXPECT_FALSE(read(kHead + kVariables + kTail).objective.second.has_value());
}

TEST(DesignFile, RefusesAFrontOfThreeOrOfOneNameTwiceOrOfAnUnknownName) {
  const std::string search = kTail.substr(kTail.find("search:"));
  const auto with = [&](const std::string& objective) {
    return error_of(kHead + kVariables + "objective:\n" + objective + search);
  };
  EXPECT_NE(with("  minimize: [expected_rms_error_pct, time_on_rig_s, swing_s]\n")
                .find("d.yaml:8: objective.minimize: a front takes two objectives, not 3"),
            std::string::npos);
  EXPECT_NE(with("  minimize: [expected_rms_error_pct]\n")
                .find("d.yaml:8: objective.minimize: a front takes two objectives, not 1"),
            std::string::npos);
  EXPECT_NE(with("  minimize:\n    - swing_s\n    - swing_s\n")
                .find("d.yaml:10: objective.minimize: 'swing_s' is named twice"),
            std::string::npos)
      << with("  minimize:\n    - swing_s\n    - swing_s\n");
  EXPECT_NE(with("  minimize: [expected_rms_error_pct, minutes]\n")
                .find("d.yaml:8: objective.minimize: 'minutes' names nothing the model computes"),
            std::string::npos);
  EXPECT_NE(with("  minimize: [expected_rms_error_pct, ~]\n").find("d.yaml:8: objective.minimize:"),
            std::string::npos);
  EXPECT_NE(with("  minimize: [expected_rms_error_pct, swing_s]\n"
                 "  time_on_rig_weight_pct_per_s: 0.1\n")
                .find("d.yaml:9: objective.time_on_rig_weight_pct_per_s: a weight folds"),
            std::string::npos);
  EXPECT_NE(with("  minimize: expected_rms_error_pct\n  front_points: 3\n")
                .find("d.yaml:9: objective.front_points: is for two objectives"),
            std::string::npos);
  EXPECT_NE(with("  minimize: [expected_rms_error_pct, swing_s]\n  front_points: 1\n")
                .find("d.yaml:9: objective.front_points:"),
            std::string::npos);
}

TEST(DesignFile, TheReferenceIsThePotOrTheBaseScenesEncoder) {
  EXPECT_FALSE(read(kHead + kVariables + kTail).encoder_reference);
  const std::string encoder = "design: {name: t}\nbase: paper_idg300_encoder.yaml\n";
  EXPECT_TRUE(read(encoder + "reference: encoder\n" + kVariables + kTail).encoder_reference);
  EXPECT_NE(error_of(kHead + "reference: encoder\n" + kVariables + kTail)
                .find("d.yaml:3: reference: the base scene has no encoder"),
            std::string::npos);
  EXPECT_NE(error_of(encoder + "reference: laser\n" + kVariables + kTail)
                .find("d.yaml:3: reference: 'laser' is not pot or encoder"),
            std::string::npos);
}

TEST(DesignFile, RefusesAnAlgorithmNloptDoesNotHave) {
  std::string text = kHead + kVariables + kTail;
  text.replace(text.find("GN_DIRECT_L"), 11, "GN_MAGIC");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("d.yaml:9: search.global.algorithm: 'GN_MAGIC' is not an NLopt algorithm"),
            std::string::npos)
      << e;
  std::string local = kHead + kVariables + kTail;
  local.replace(local.find("LN_BOBYQA"), 9, "LD_LBFGS");  // NLopt's, but needs gradients
  EXPECT_NE(error_of(local).find("search.local.algorithm: 'LD_LBFGS' is NLopt's, but"),
            std::string::npos);
}

TEST(DesignFile, RefusesHostileValues) {
  EXPECT_NE(error_of(kHead + "variables:\n  trial.release_deg: {min: .nan, max: -20}\n" + kTail)
                .find("variables.trial.release_deg.min: must be a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "variables:\n  trial.release_deg: {min: ~, max: -20}\n" + kTail)
                .find("variables.trial.release_deg.min: expected a number"),
            std::string::npos);
  EXPECT_NE(error_of(kHead +
                     "variables:\n  trial.release_deg: {min: -30, max: -20}\n"
                     "  trial.release_deg: {min: -30, max: -20}\n" +
                     kTail)
                .find("given twice"),
            std::string::npos);
  EXPECT_NE(
      error_of(kHead + "variables:\n  calibrate.zero_rate_scale: {choices: [true, true]}\n" + kTail)
          .find("'true' is given twice"),
      std::string::npos);
  EXPECT_NE(error_of("design: {name: ../x}\nbase: paper_idg300.yaml\n" + kVariables + kTail)
                .find("design.name"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "set:\n  trial.release_deg: -30\n" + kVariables + kTail)
                .find("variables.trial.release_deg: also under set (line 4)"),
            std::string::npos);
}

}  // namespace
}  // namespace gyrorig::design
