#pragma once
// The rig as plain parameters: what scenes/ reads from YAML and sim/ builds in Simbody.
// Units are in every name; angles are degrees here (they come from files) and are converted
// to radians inside the physics. Each struct's visit_fields lists its keys (unit, range, doc)
// for the scene reader and scenes/README.md. Public headers stay C++17 and Simbody-free.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gyrorig/core/fields.hpp"

namespace gyrorig::sim {

// Frames: ground G has +y up (gravity along -y when level) and the pivot axis along +z,
// pointing towards the camera. The arm frame B has its origin on the pivot axis, +z along
// the pivot axis and -y along the arm towards the bob; at theta = 0 the arm hangs straight
// down and B coincides with G. theta is positive counter-clockwise seen from +z.

enum class Shape { kBrick, kCylinder, kSphere };

// In the order the scene reader lists them in its error message.
inline std::array<std::pair<Shape, const char*>, 3> enum_names(Shape) {
  return {{{Shape::kCylinder, "cylinder"}, {Shape::kBrick, "brick"}, {Shape::kSphere, "sphere"}}};
}

// A solid part welded to the arm, with its own Simbody body and decoration.
struct PartSpec {
  std::string name;
  Shape shape = Shape::kCylinder;
  // kBrick: full edge lengths along B's x, y, z. kCylinder: radius_m and length_m along the
  // cylinder axis, which is B's z (the pivot axis) unless axis_along_arm. kSphere: radius_m.
  double size_x_m = 0.0, size_y_m = 0.0, size_z_m = 0.0;
  double radius_m = 0.0, length_m = 0.0;
  bool axis_along_arm = false;
  double mass_kg = 0.0;
  double distance_m = 0.0;  // centre's distance from the pivot axis along the arm (B's -y)
  double offset_z_m = 0.0;  // centre's offset along the pivot axis
  std::array<double, 3> color_rgb{0.6, 0.6, 0.6};
};

struct ArmSpec {
  double length_m = 0.5;          // from the pivot axis to the arm's far end
  double overhang_m = 0.03;       // the arm extends this far above the pivot axis
  double width_m = 0.025;         // along B's x
  double thickness_m = 0.006;     // along B's z
  double density_kg_m3 = 2700.0;  // used when mass_kg is not given
  std::optional<double> mass_kg;  // overrides density when given
  std::array<double, 3> color_rgb{0.75, 0.76, 0.78};
};

// The IMU breakout board and its bracket, each its own body.
struct ImuSpec {
  std::string board = "idg300";  // channel prefix, e.g. idg300_gyro_y
  double distance_m = 0.30;      // board centre from the pivot axis along the arm
  // Board centre off the arm's mid-plane, along the pivot axis. The default puts the
  // bracket's inner edge on the front face of the default arm: 0.003 + 0.035 / 2.
  double offset_z_m = 0.0205;
  double mass_kg = 0.008;
  double size_x_m = 0.03, size_y_m = 0.03, size_z_m = 0.0016;  // in the board frame
  // Board frame I relative to B: body-fixed x-y-z rotation sequence in degrees. The default
  // points the board's +y along the pivot axis (+z of B): the paper's "Z-X plane, YR axis",
  // with the component side facing up the arm (+z_I = +y_B, so at rest the accelerometer's
  // z reads +1 g) and +x_I = -x_B.
  std::array<double, 3> mounting_rpy_deg{-90.0, 0.0, 180.0};
  // The bracket is a plate in the board frame, directly under the board (along -z_I,
  // touching it), centred on the board's x-y centre; its sizes are along I's axes.
  double bracket_mass_kg = 0.012;
  double bracket_size_x_m = 0.035, bracket_size_y_m = 0.035, bracket_size_z_m = 0.003;
};

// The defaults are the paper rig's (scenes/paper_idg300.yaml): assumed values, chosen so a
// -40 deg release swings for about 70 s (docs/physics.md). Zero turns a loss off.
struct PivotSpec {
  double viscous_Nms_per_rad = 0.011;    // MobilityLinearDamper
  double coulomb_Nm = 1e-3;              // bearing friction torque magnitude
  double air_drag_Nms2_per_rad2 = 2e-4;  // torque = -k * omega * |omega|
  double axle_radius_m = 0.004;          // drawn only
};

// Everything not on the arm: drawn from ground-body decorations, no dynamics.
struct FrameSpec {
  double pivot_height_m = 0.65;  // pivot axis above the base platform's top
  double base_size_x_m = 0.40, base_size_y_m = 0.02, base_size_z_m = 0.25;
  double post_size_m = 0.03;  // square posts either side of the arm
  double post_gap_m = 0.08;   // between the posts' inner faces
};

struct EnvironmentSpec {
  double gravity_m_s2 = 9.81;
  // Platform level error: rotation of the whole rig about ground x (tilts the pivot axis out
  // of horizontal) and about ground z (in the swing plane: shifts the rest angle).
  double tilt_x_deg = 0.0;
  double tilt_z_deg = 0.0;
};

// The paper rig's bob (assumed): a steel disc, 60 mm across and 25 mm thick, 0.45 m down.
inline PartSpec default_bob() {
  PartSpec p;
  p.name = "bob";
  p.shape = Shape::kCylinder;
  p.radius_m = 0.03;
  p.length_m = 0.025;
  p.mass_kg = 0.55;
  p.distance_m = 0.45;
  p.color_rgb = {0.55, 0.57, 0.62};
  return p;
}

// RigSpec{} is the paper rig (scenes/paper_idg300.yaml), with the IDG-300 board.
struct RigSpec {
  ArmSpec arm;
  PartSpec bob = default_bob();
  std::vector<PartSpec> dead_weights;
  ImuSpec imu;
  PivotSpec pivot;
  FrameSpec frame;
  EnvironmentSpec environment;
  double potentiometer_radius_m = 0.015;  // drawn only, on the pivot axis behind the posts
};

// One trial: hold at the stopper, release, swing until it dies out.
struct TrialSpec {
  double release_deg = -40.0;
  double rest_s = 5.0;               // held at the stopper before release (recorded)
  double max_duration_s = 120.0;     // after release
  double stop_amplitude_deg = 0.5;   // the trial ends when a swing peak falls below this
  double post_stop_s = 0.0;          // recording continues this long after the stop
  double internal_rate_Hz = 2000.0;  // truth trace rate
  // RungeKuttaMerson accuracy. 1e-7 keeps the truth's energy error near 1e-6 and its period
  // error near 1e-7 over 60 s (docs/performance_physics.md). What sets it is the anharmonic
  // self-calibration, which reads the period's growth with amplitude and nothing else: at
  // 1e-6 the integrator's own amplitude-dependent period error moved that Kc by +0.018 % on
  // the paper's rig (noise-free, 24-bit), at 1e-7 by +0.003 %, at 1e-8 by +0.0004 %. The
  // methods against the pot do not see it (the gyro and the pot read the same motion).
  double integrator_accuracy = 1e-7;
};

// ---- The scene keys of each struct (scenes/README.md's "rig, trial" table is made from these).

namespace fields {
using core::FieldInfo;
using core::Range;
// Bounded as well as positive: a subnormal mass or a 1e200 m bar gives Simbody a NaN inertia.
// A micrometre to 100 m and a microgram to 10 t hold every bench rig with a wide margin.
inline const Range kLength = Range::above(1e-6, 100.0);   // m
inline const Range kMass = Range::above(1e-9, 1e4);       // kg
inline const Range kPlace = Range::between(-10.0, 10.0);  // m: positions may be negative
inline const Range kColour = Range::between(0.0, 1.0);

inline const char* shape_name(Shape s) {
  for (const auto& [e, name] : enum_names(s)) {
    if (e == s) return name;
  }
  return "cylinder";
}
}  // namespace fields

// `named`: a dead weight (its name is a key, its placement has no default); else the bob.
// A size key is required when its default cannot serve (zero) and rejected by name when the
// shape does not use it.
template <class V, class S, core::if_is<S, PartSpec> = 0>
void visit_part_fields(V& v, S& p, bool named) {
  using namespace fields;
  if (named) {
    v.field("name", p.name,
            FieldInfo("–", "the part's name")
                .shown_default("dead_weight_<i>")
                .and_also("unique, not arm/bob/imu_board/imu_bracket"));
  }
  v.field("shape", p.shape, {"–", "the part's solid"});
  const bool brick = p.shape == Shape::kBrick, cylinder = p.shape == Shape::kCylinder;
  const std::string by = std::string("shape '") + shape_name(p.shape) + "'";
  auto size = [&](const char* doc, double value, bool used) {
    return FieldInfo("m", doc, kLength).set_if(value == 0.0, core::kRequired).unused_if(!used, by);
  };
  v.field("size_x_m", p.size_x_m,
          size("brick edge along the arm frame's x (swing plane); brick only", p.size_x_m, brick));
  v.field(
      "size_y_m", p.size_y_m,
      size("brick edge along the arm frame's y (along the arm); brick only", p.size_y_m, brick));
  v.field("size_z_m", p.size_z_m,
          size("brick edge along the arm frame's z (pivot axis); brick only", p.size_z_m, brick));
  v.field("radius_m", p.radius_m,
          size("cylinder or sphere radius (not for a brick)", p.radius_m, !brick));
  v.field("length_m", p.length_m,
          size("cylinder length along its axis (cylinder only)", p.length_m, cylinder));
  v.field("axis_along_arm", p.axis_along_arm,
          FieldInfo("–", "cylinder axis along the arm instead of the pivot axis (cylinder only)")
              .unused_if(!cylinder, by));
  v.field("mass_kg", p.mass_kg,
          FieldInfo("kg", "mass (uniform solid)", kMass).set_if(p.mass_kg == 0.0, core::kRequired));
  v.field("distance_m", p.distance_m,
          FieldInfo("m", "centre from the pivot axis, along the arm", kPlace)
              .set_if(named, core::kRequired));
  v.field("offset_z_m", p.offset_z_m,
          {"m", "centre off the arm's mid-plane, along the pivot axis", kPlace});
  v.field("color_rgb", p.color_rgb, {"–", "drawing colour", kColour});
}

template <class V, class S, core::if_is<S, PartSpec> = 0>
void visit_fields(V& v, S& p) {
  visit_part_fields(v, p, true);
}

template <class V, class S, core::if_is<S, ArmSpec> = 0>
void visit_fields(V& v, S& a) {
  using namespace fields;
  v.field("length_m", a.length_m, {"m", "pivot axis to the arm's far end", kLength});
  v.field("overhang_m", a.overhang_m,
          {"m", "how far the bar extends above the pivot axis", Range::between(0.0, 10.0)});
  v.field("width_m", a.width_m, {"m", "bar width, in the swing plane", kLength});
  v.field("thickness_m", a.thickness_m, {"m", "bar thickness, along the pivot axis", kLength});
  v.field("density_kg_m3", a.density_kg_m3,
          {"kg/m³", "bar material (aluminium), used without `mass_kg`", Range::above(1e-3, 1e5)});
  v.field(
      "mass_kg", a.mass_kg,
      FieldInfo("kg", "bar mass; overrides the density", kMass).shown_default("(from density)"));
  v.field("color_rgb", a.color_rgb, {"–", "drawing colour", kColour});
}

template <class V, class S, core::if_is<S, ImuSpec> = 0>
void visit_fields(V& v, S& m) {
  using namespace fields;
  v.field(
      "board", m.board,
      FieldInfo("–", "which breakout: the sensors' channel prefix").one_of({"idg300", "idg500"}));
  v.field("distance_m", m.distance_m,
          {"m", "board centre from the pivot axis, along the arm", kPlace});
  v.field(
      "offset_z_m", m.offset_z_m,
      {"m", "board centre off the arm's mid-plane (default: the bracket's edge on the arm's face)",
       kPlace});
  v.field("mass_kg", m.mass_kg, {"kg", "board mass", kMass});
  v.field("size_x_m", m.size_x_m, {"m", "board edge along its own x", kLength});
  v.field("size_y_m", m.size_y_m, {"m", "board edge along its own y", kLength});
  v.field("size_z_m", m.size_z_m, {"m", "board edge along its own z (thickness)", kLength});
  v.field("mounting_rpy_deg", m.mounting_rpy_deg,
          {"°",
           "board frame from the arm frame, body-fixed x-y-z; the default puts the board's y on "
           "the pivot axis (the paper's \"Z-X plane, YR axis\"), component side up the arm",
           Range::between(-360.0, 360.0)});
  v.field("bracket_mass_kg", m.bracket_mass_kg, {"kg", "the mounting bracket's mass", kMass});
  v.field("bracket_size_x_m", m.bracket_size_x_m,
          {"m", "bracket plate under the board, edge along the board's x", kLength});
  v.field("bracket_size_y_m", m.bracket_size_y_m,
          {"m", "bracket plate edge along the board's y", kLength});
  v.field("bracket_size_z_m", m.bracket_size_z_m,
          {"m", "bracket plate edge along the board's z (thickness)", kLength});
}

template <class V, class S, core::if_is<S, PivotSpec> = 0>
void visit_fields(V& v, S& p) {
  using namespace fields;
  const Range loss = Range::between(0.0, 100.0);
  v.field("viscous_Nms_per_rad", p.viscous_Nms_per_rad,
          {"N·m·s/rad", "viscous damping c (Simbody MobilityLinearDamper); 0 turns it off", loss});
  // Any T_c in range is simulated exactly: at or above gravity's torque at the release
  // (1.9 N·m for the paper rig at −40°) the arm never leaves the stopper and the trial records
  // no swing, as a release at rest does; that is the physics, so it is not refused.
  v.field("coulomb_Nm", p.coulomb_Nm,
          {"N·m",
           "Coulomb friction torque T_c, static = kinetic, exact stick/slip (docs/physics.md); "
           "from m g d \\|sin(release)\\| up the arm stays at the stopper; 0 turns it off",
           loss});
  v.field("air_drag_Nms2_per_rad2", p.air_drag_Nms2_per_rad2,
          {"N·m·s²/rad²", "quadratic drag k: torque −k ω\\|ω\\|; 0 turns it off", loss});
  v.field("axle_radius_m", p.axle_radius_m, {"m", "drawn only", kLength});
}

template <class V, class S, core::if_is<S, FrameSpec> = 0>
void visit_fields(V& v, S& f) {
  using namespace fields;
  v.field("pivot_height_m", f.pivot_height_m,
          FieldInfo("m", "pivot axis above the base platform's top (drawn)", kLength)
              .and_also("> `rig.arm.length_m`"));
  v.field("base_size_x_m", f.base_size_x_m, {"m", "base platform edge along x (drawn)", kLength});
  v.field("base_size_y_m", f.base_size_y_m, {"m", "base platform thickness (drawn)", kLength});
  v.field("base_size_z_m", f.base_size_z_m, {"m", "base platform edge along z (drawn)", kLength});
  v.field("post_size_m", f.post_size_m,
          {"m", "square posts either side of the arm (drawn)", kLength});
  v.field("post_gap_m", f.post_gap_m, {"m", "between the posts' inner faces (drawn)", kLength});
}

template <class V, class S, core::if_is<S, EnvironmentSpec> = 0>
void visit_fields(V& v, S& e) {
  using namespace fields;
  // Anywhere from the Moon to Jupiter; zero would leave no pendulum.
  v.field("gravity_m_s2", e.gravity_m_s2,
          {"m/s²", "gravity's magnitude", Range::between(1.0, 30.0)});
  // A platform levelled by eye and spirit level is off by a degree or two, not tens.
  const Range tilt = Range::between(-30.0, 30.0);
  v.field("tilt_x_deg", e.tilt_x_deg,
          {"°",
           "platform level error about x: tilts the pivot axis, leaves g cos(tilt) in the "
           "swing plane",
           tilt});
  v.field("tilt_z_deg", e.tilt_z_deg,
          {"°", "platform level error in the swing plane: the arm rests at −tilt_z_deg", tilt});
}

template <class V, class S, core::if_is<S, RigSpec> = 0>
void visit_fields(V& v, S& r) {
  using namespace fields;
  v.child("arm", r.arm, {"", "the bar from the pivot axis to the bob"});
  v.child("bob", r.bob, {"", "the mass at the arm's end"},
          [](auto& bv, auto& bob) { visit_part_fields(bv, bob, false); });
  v.list("dead_weights", r.dead_weights,
         {"–", "extra masses, each a part welded to the arm (one body with it for the dynamics)"},
         [](std::size_t i) {
           PartSpec p;
           p.name = "dead_weight_" + std::to_string(i);
           return p;
         });
  v.child("imu", r.imu, {"", "the IMU breakout board and its bracket"});
  v.child("pivot", r.pivot, {"", "the bearing's losses"});
  // The potentiometer is drawn with the frame, so its key lives there.
  v.child("frame", r.frame, {"", "everything not on the arm: drawn only, no dynamics"},
          [&r](auto& fv, auto& f) {
            visit_fields(fv, f);
            fv.field("potentiometer_radius_m", r.potentiometer_radius_m,
                     {"m", "potentiometer housing behind the back post (drawn)", kLength});
          });
  v.child("environment", r.environment, {"", "gravity and the platform's level"});
}

template <class V, class S, core::if_is<S, TrialSpec> = 0>
void visit_fields(V& v, S& t) {
  using namespace fields;
  const Range rest = Range::between(0.0, 600.0);
  v.field("release_deg", t.release_deg,
          {"°", "the stopper: release angle, zero speed", Range::between(-170.0, 170.0)});
  v.field("rest_s", t.rest_s, {"s", "held at the stopper before the release (recorded)", rest});
  v.field("max_duration_s", t.max_duration_s,
          {"s", "longest swing after the release", Range::above(0.0, 600.0)});
  v.field("stop_amplitude_deg", t.stop_amplitude_deg,
          {"°", "the swing ends at the first turning point closer than this to rest",
           Range::between(0.0, 90.0)});
  v.field("post_stop_s", t.post_stop_s, {"s", "recording goes on this long after the stop", rest});
  // At least the paper logger's 200 Hz; at most 10 kHz keeps the longest trial's trace
  // (600 s + rests, 80 bytes a sample) under about 0.6 GB.
  v.field("internal_rate_Hz", t.internal_rate_Hz,
          {"Hz", "rate of the truth trace the sensors sample", Range::between(200.0, 10000.0)});
  v.field("integrator_accuracy", t.integrator_accuracy,
          {"–", "RungeKuttaMerson accuracy (speed against error: docs/performance_physics.md)",
           Range::between(1e-10, 1e-3)});
}

}  // namespace gyrorig::sim
