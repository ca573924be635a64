#pragma once
// The rig as plain parameters: what scenes/ reads from YAML and sim/ builds in Simbody.
// Units are in every name; angles are degrees here (they come from files) and are converted
// to radians inside the physics. Public headers stay C++17 and Simbody-free.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace gyrorig::sim {

// Frames: ground G has +y up (gravity along -y when level) and the pivot axis along +z,
// pointing towards the camera. The arm frame B has its origin on the pivot axis, +z along
// the pivot axis and -y along the arm towards the bob; at theta = 0 the arm hangs straight
// down and B coincides with G. theta is positive counter-clockwise seen from +z.

enum class Shape { kBrick, kCylinder, kSphere };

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
  double viscous_Nms_per_rad = 0.011;     // MobilityLinearDamper
  double coulomb_Nm = 1e-3;               // bearing friction torque magnitude
  double coulomb_smoothing_rad_s = 0.01;  // tanh regularisation speed (see docs/physics.md)
  double air_drag_Nms2_per_rad2 = 2e-4;   // torque = -k * omega * |omega|
  double axle_radius_m = 0.004;           // drawn only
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
  // RungeKuttaMerson accuracy. 1e-6 keeps the truth's energy error near 1e-5 and its period
  // error near 1e-6 over 60 s (docs/performance.md), far below what the 12-bit logger can
  // see, at about 80 ms per simulated minute; tighten it for validation runs.
  double integrator_accuracy = 1e-6;
};

}  // namespace gyrorig::sim
