// The reader visitor: a struct read by its field list, with the list's ranges, required keys,
// choices, unused keys, axis maps and presets, and errors naming the full key path.
#include "field_reader.hpp"

#include <gtest/gtest.h>

#include "gyrorig/sensors/suite_fields.hpp"
#include "gyrorig/sim/rig_spec.hpp"
#include "support/scene_error_of.hpp"

namespace gyrorig::scene {
namespace {

template <class S>
std::string error_reading(const std::string& yaml, S spec) {
  return testing::scene_error_of([&] {
    YamlReader root(YAML::Load(yaml), "f.yaml", "");
    YamlReader r = root.child("s");
    FieldReader fields(r);
    visit_fields(fields, spec);
    r.finish();
  });
}

template <class S>
S read(const std::string& yaml, S spec, YAML::Node* resolved = nullptr) {
  YamlReader root(YAML::Load(yaml), "f.yaml", "");
  YamlReader r = root.child("s");
  FieldReader fields(r);
  visit_fields(fields, spec);
  r.finish();
  if (resolved) *resolved = root.resolved()["s"];
  return spec;
}

TEST(FieldReader, RejectsAnOutOfRangeValueWithItsKeyPath) {
  EXPECT_EQ(error_reading("s:\n  pivot:\n    coulomb_Nm: 101\n", sim::RigSpec{}),
            "f.yaml:3: s.pivot.coulomb_Nm: value 101 is out of range: must be between 0 and 100");
  EXPECT_EQ(error_reading("s:\n  board:\n    gyro:\n      axes:\n        y: {lpf: {order: 5}}\n",
                          sensors::paper_suite("idg300")),
            "f.yaml:5: s.board.gyro.axes.y.lpf.order: value 5 is out of range: must be between 0 "
            "and 4");
}

TEST(FieldReader, TakesDefaultsFromTheStructAndRecordsThem) {
  YAML::Node resolved;
  sim::TrialSpec t = read("s: {rest_s: 2}\n", sim::TrialSpec{}, &resolved);
  EXPECT_EQ(t.rest_s, 2.0);
  EXPECT_EQ(t.release_deg, sim::TrialSpec{}.release_deg);
  EXPECT_EQ(resolved["release_deg"].as<double>(), -40.0);
  // The file's order is the list's.
  EXPECT_EQ(resolved.begin()->first.as<std::string>(), "release_deg");
}

TEST(FieldReader, RequiredAndUnusedKeysFollowTheShape) {
  EXPECT_EQ(
      error_reading("s:\n  dead_weights:\n    - {shape: sphere, mass_kg: 1, distance_m: 0.4}\n",
                    sim::RigSpec{}),
      "f.yaml:3: s.dead_weights[0].radius_m: required key is missing");
  EXPECT_EQ(error_reading("s:\n  bob: {shape: sphere, length_m: 0.1}\n", sim::RigSpec{}),
            "f.yaml:2: s.bob.length_m: not used by shape 'sphere'");
  const sim::RigSpec rig = read(
      "s:\n  bob: {shape: brick, size_x_m: 0.1, size_y_m: 0.2, size_z_m: 0.3}\n", sim::RigSpec{});
  EXPECT_TRUE(rig.bob.shape == sim::Shape::kBrick);
  EXPECT_EQ(rig.bob.size_z_m, 0.3);
  EXPECT_EQ(rig.bob.radius_m, sim::default_bob().radius_m);  // kept, unused
}

TEST(FieldReader, AxisMapsLeaveTheOwnAxisOut) {
  const auto s = read("s: {board: {gyro: {axes: {y: {cross_axis_pct: {x: 2.5}}}}}}\n",
                      sensors::paper_suite("idg300"));
  EXPECT_EQ(s.board.gyro.axes[1].cross_axis_pct, (std::array<double, 3>{2.5, 0.0, 1.0}));
  EXPECT_EQ(error_reading("s:\n  board:\n    gyro:\n      axes:\n        y:\n          "
                          "cross_axis_pct: {y: 1}\n",
                          sensors::paper_suite("idg300")),
            "f.yaml:6: s.board.gyro.axes.y.cross_axis_pct.y: unknown key (check the spelling; "
            "scenes/README.md lists every key)");
}

TEST(FieldReader, APresetKeyReloadsThePartAtTheBoardsSupply) {
  const auto s = read("s: {board: {supply_V: 3.3, gyro: {preset: IDG-500}}}\n",
                      sensors::paper_suite("idg300"));
  EXPECT_EQ(s.board.gyro.part, "IDG-500");
  ASSERT_EQ(s.board.gyro.axes.size(), 4u);
  EXPECT_DOUBLE_EQ(s.board.gyro.axes[0].rail_high_V, 3.3 - 0.05);
  // The accelerometer's preset is reloaded too: ratiometric to the new supply.
  EXPECT_DOUBLE_EQ(s.board.accel.axes[0].nominal_scale_V_per_g, 0.3 * 3.3 / 3.0);
}

TEST(FieldReader, AReaderDefaultFollowsTheKeyItNames) {
  const auto s = read("s: {logger: {vref_V: 2.5}}\n", sensors::paper_suite("idg300"));
  EXPECT_EQ(s.logger.input_max_V, 2.5);
}

TEST(FieldReader, OpensMappingsForChecksAcrossThem) {
  YamlReader root(YAML::Load("s:\n  frame:\n    post_gap_m: 0.1\n"), "f.yaml", "");
  YamlReader r = root.child("s");
  sim::RigSpec rig;
  FieldReader fields(r);
  visit_fields(fields, rig);
  EXPECT_EQ(testing::scene_error_of([&] { fields.at("frame").fail("post_gap_m", "too wide"); }),
            "f.yaml:3: s.frame.post_gap_m: too wide");
  EXPECT_THROW(fields.at("nowhere"), std::out_of_range);
}

}  // namespace
}  // namespace gyrorig::scene
