#include "yaml_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "support/scene_error_of.hpp"

namespace gyrorig::scene {
namespace {

YamlReader reader_of(const std::string& text) { return YamlReader(YAML::Load(text), "s.yaml", ""); }

std::string error_of(const std::function<void()>& f) { return testing::scene_error_of(f); }

TEST(YamlReader, ReadsValuesAndFallsBackToDefaults) {
  auto r = reader_of("a_m: 2.5\nn: 3\nflag: true\nname: arm\nv: [1, 2, 3]\n");
  EXPECT_EQ(r.number("a_m", 1.0), 2.5);
  EXPECT_EQ(r.number("b_m", 7.0), 7.0);
  EXPECT_EQ(r.integer("n", 0, 0, 10), 3);
  EXPECT_TRUE(r.boolean("flag", false));
  EXPECT_EQ(r.text("name", ""), "arm");
  EXPECT_EQ(r.numbers("v", {0, 0, 0}), (std::vector<double>{1, 2, 3}));
  EXPECT_FALSE(r.optional_number("absent_s").has_value());
  r.finish();
}

TEST(YamlReader, ErrorNamesFileLineAndKeyPath) {
  auto r = reader_of("rig:\n  arm:\n    length_m: -1\n");
  auto rig = r.child("rig");
  auto arm = rig.child("arm");
  EXPECT_EQ(error_of([&] { arm.number("length_m", 1.0, Range::positive()); }),
            "s.yaml:3: rig.arm.length_m: value -1 is out of range: must be greater than 0");
}

TEST(YamlReader, RejectsUnknownKeysWithTheirLine) {
  auto r = reader_of("mass_kg: 1\nmas_kg: 2\n");
  r.number("mass_kg", 0.0);
  EXPECT_EQ(error_of([&] { r.finish(); }),
            "s.yaml:2: mas_kg: unknown key (check the spelling; scenes/README.md lists every "
            "key)");
}

// yaml-cpp would keep the first of two equal keys and drop the second without a word.
TEST(YamlReader, RejectsAKeyGivenTwiceWithTheSecondLine) {
  EXPECT_EQ(error_of([] { reader_of("mass_kg: 1\nother: 0\nmass_kg: 2\n"); }),
            "s.yaml:3: mass_kg: given twice in one mapping; keep one");
  auto r = reader_of("rig:\n  arm:\n    length_m: 1\n    length_m: 2\n");
  auto rig = r.child("rig");
  EXPECT_EQ(error_of([&] { rig.child("arm"); }),
            "s.yaml:4: rig.arm.length_m: given twice in one mapping; keep one");
}

// An empty value is refused by its key, never read as the default; an empty section is
// all defaults.
TEST(YamlReader, RejectsAnEmptyValueButNotAnEmptySection) {
  for (const char* text : {"mass_kg: ~\n", "mass_kg:\n", "mass_kg: null\n"}) {
    auto r = reader_of(text);
    EXPECT_EQ(error_of([&] { r.number("mass_kg", 1.0); }),
              "s.yaml:1: mass_kg: is empty: give a value, or leave the key out for its default")
        << text;
  }
  auto r = reader_of("rig:\n");
  auto rig = r.child("rig");
  EXPECT_EQ(rig.number("length_m", 0.5), 0.5);
}

// A bad --set path is the user's mistake, said in gyrorig's words (issue 9: these escaped as
// "stoul" and a yaml-cpp message with exit status 1).
TEST(ApplyOverride, BadIndicesAndTooDeepPathsAreInputErrors) {
  for (const char* set :
       {"rig.dead_weights[99999999999999999999].mass_kg=1", "rig.dead_weights[-1].mass_kg=1",
        "rig.dead_weights[x].mass_kg=1", "rig.bob.mass_kg.x.y=1"}) {
    YAML::Node root = YAML::Load("rig:\n  bob:\n    mass_kg: 1\n  dead_weights: []\n");
    const std::string e = error_of([&] { apply_override(root, set); });
    EXPECT_EQ(e.rfind(std::string("--set ") + set + ": ", 0), 0u) << e;
  }
}

TEST(YamlReader, RejectsWrongTypesNanInfinityAndMissing) {
  auto r = reader_of("a: abc\nb: .nan\nc: .inf\nd: [1]\ne: maybe\n");
  EXPECT_NE(error_of([&] { r.number("a", 0); }).find("a: expected a number, got 'abc'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.number("b", 0); }).find("b: must be a finite number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.number("c", 0); }).find("c: must be a finite number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.number("d", 0); }).find("d: expected a single value"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.boolean("e", false); }).find("e: expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.required_number("f"); }).find("f: required key is missing"),
            std::string::npos);
}

TEST(YamlReader, ChoiceListsTheAllowedValues) {
  auto r = reader_of("shape: cube\n");
  EXPECT_NE(error_of([&] {
              r.choice("shape", "brick", {"brick", "cylinder"});
            }).find("'cube' is not one of: brick, cylinder"),
            std::string::npos);
}

TEST(YamlReader, ResolvedHoldsEveryKeyReadWithTheValueUsed) {
  auto r = reader_of("given_m: 2\nlist:\n  - {x: 1}\n");
  r.number("given_m", 0);
  r.number("default_s", 4.5);
  auto sub = r.child("sub");
  sub.boolean("on", true);
  auto items = r.children("list");
  ASSERT_EQ(items.size(), 1u);
  items[0].number("x", 0);
  items[0].number("y", 9);
  const YAML::Node out = r.resolved();
  EXPECT_EQ(out["given_m"].as<double>(), 2.0);
  EXPECT_EQ(out["default_s"].as<double>(), 4.5);
  EXPECT_TRUE(out["sub"]["on"].as<bool>());
  EXPECT_EQ(out["list"][0]["x"].as<double>(), 1.0);
  EXPECT_EQ(out["list"][0]["y"].as<double>(), 9.0);
}

TEST(YamlReader, ResolvedNumbersRoundTripExactly) {
  auto r = reader_of("x: 0.1\n");
  const double x = r.number("x", 0);
  YAML::Emitter e;
  e << r.resolved();
  EXPECT_EQ(YAML::Load(e.c_str())["x"].as<double>(), x);
}

TEST(ApplyOverride, SetsNestedAndIndexedKeysAsYamlValues) {
  YAML::Node root = YAML::Load("rig:\n  pivot: {viscous_Nms_per_rad: 1}\n  w: [{m: 1}, {m: 2}]\n");
  apply_override(root, "rig.pivot.viscous_Nms_per_rad=0");
  apply_override(root, "rig.w[1].m=0.25");
  apply_override(root, "trial.release_deg=-30");
  EXPECT_EQ(root["rig"]["pivot"]["viscous_Nms_per_rad"].as<double>(), 0.0);
  EXPECT_EQ(root["rig"]["w"][1]["m"].as<double>(), 0.25);
  EXPECT_EQ(root["trial"]["release_deg"].as<double>(), -30.0);
}

TEST(ApplyOverride, RejectsMalformedAssignments) {
  YAML::Node root = YAML::Load("a: {b: [1]}\n");
  EXPECT_THROW(apply_override(root, "novalue"), core::InputError);
  EXPECT_THROW(apply_override(root, "=3"), core::InputError);
  EXPECT_THROW(apply_override(root, "a..b=3"), core::InputError);
  EXPECT_THROW(apply_override(root, "a.b[5]=3"), core::InputError);
  EXPECT_THROW(apply_override(root, "a.c=[1, 2"), core::InputError);
}

}  // namespace
}  // namespace gyrorig::scene

namespace gyrorig::scene {
namespace {

TEST(ApplyOverride, ErrorsOnOverriddenKeysSayTheyCameFromSet) {
  YAML::Node root = YAML::Load("arm:\n  length_m: 1\n");
  apply_override(root, "arm.width_m=-2");
  YamlReader r(root, "s.yaml", "");
  auto arm = r.child("arm");
  arm.number("length_m", 1.0);
  EXPECT_EQ(error_of([&] { arm.number("width_m", 1.0, Range::positive()); }),
            "s.yaml (--set): arm.width_m: value -2 is out of range: must be greater than 0");
}

}  // namespace
}  // namespace gyrorig::scene
