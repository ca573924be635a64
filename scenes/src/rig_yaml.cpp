// The rig: and trial: sections. Every key, unit, default and range is listed in
// scenes/README.md ("rig, trial"); the defaults are those of sim/rig_spec.hpp.
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sections.hpp"

namespace gyrorig::scene {

namespace {

// (0, max]: strictly positive and bounded.
Range up_to(double max) { return {0.0, max, true}; }

const Range kLength = Range::positive();           // m
const Range kMass = Range::positive();             // kg
const Range kPlace = Range::between(-10.0, 10.0);  // m: positions may be negative
const Range kColour = Range::between(0.0, 1.0);

std::array<double, 3> rgb(YamlReader& r, const std::array<double, 3>& def) {
  const auto v = r.numbers("color_rgb", {def[0], def[1], def[2]}, kColour);
  return {v[0], v[1], v[2]};
}

std::string shape_name(sim::Shape s) {
  switch (s) {
    case sim::Shape::kBrick:
      return "brick";
    case sim::Shape::kCylinder:
      return "cylinder";
    case sim::Shape::kSphere:
      return "sphere";
  }
  return "cylinder";
}

sim::Shape shape_of(const std::string& name) {
  if (name == "brick") return sim::Shape::kBrick;
  if (name == "sphere") return sim::Shape::kSphere;
  return sim::Shape::kCylinder;
}

// A size key of a part: required when the default cannot serve (zero), rejected by name
// when the shape does not use it.
double size(YamlReader& r, const std::string& key, double def, bool used,
            const std::string& shape) {
  if (!used) {
    if (r.has(key)) r.fail(key, "not used by shape '" + shape + "'");
    return def;
  }
  return def > 0.0 ? r.number(key, def, kLength) : r.required_number(key, kLength);
}

sim::PartSpec read_part(YamlReader& r, const sim::PartSpec& def, bool named) {
  sim::PartSpec p = def;
  if (named) p.name = r.text("name", def.name);
  const std::string shape =
      r.choice("shape", shape_name(def.shape), {"cylinder", "brick", "sphere"});
  p.shape = shape_of(shape);
  const bool brick = p.shape == sim::Shape::kBrick, cyl = p.shape == sim::Shape::kCylinder;
  p.size_x_m = size(r, "size_x_m", def.size_x_m, brick, shape);
  p.size_y_m = size(r, "size_y_m", def.size_y_m, brick, shape);
  p.size_z_m = size(r, "size_z_m", def.size_z_m, brick, shape);
  p.radius_m = size(r, "radius_m", def.radius_m, !brick, shape);
  p.length_m = size(r, "length_m", def.length_m, cyl, shape);
  if (cyl) {
    p.axis_along_arm = r.boolean("axis_along_arm", def.axis_along_arm);
  } else if (r.has("axis_along_arm")) {
    r.fail("axis_along_arm", "not used by shape '" + shape + "'");
  }
  p.mass_kg = def.mass_kg > 0.0 ? r.number("mass_kg", def.mass_kg, kMass)
                                : r.required_number("mass_kg", kMass);
  p.distance_m = named ? r.required_number("distance_m", kPlace)
                       : r.number("distance_m", def.distance_m, kPlace);
  p.offset_z_m = r.number("offset_z_m", def.offset_z_m, kPlace);
  p.color_rgb = rgb(r, def.color_rgb);
  r.finish();
  return p;
}

sim::ArmSpec read_arm(YamlReader& r) {
  const sim::ArmSpec def;
  sim::ArmSpec a;
  a.length_m = r.number("length_m", def.length_m, kLength);
  a.overhang_m = r.number("overhang_m", def.overhang_m, Range::between(0.0, 10.0));
  a.width_m = r.number("width_m", def.width_m, kLength);
  a.thickness_m = r.number("thickness_m", def.thickness_m, kLength);
  a.density_kg_m3 = r.number("density_kg_m3", def.density_kg_m3, Range::positive());
  a.mass_kg = r.optional_number("mass_kg", kMass);
  a.color_rgb = rgb(r, def.color_rgb);
  r.finish();
  return a;
}

sim::ImuSpec read_imu(YamlReader& r) {
  const sim::ImuSpec def;
  sim::ImuSpec m;
  m.board = r.choice("board", def.board, {"idg300", "idg500"});
  m.distance_m = r.number("distance_m", def.distance_m, kPlace);
  m.offset_z_m = r.number("offset_z_m", def.offset_z_m, kPlace);
  m.mass_kg = r.number("mass_kg", def.mass_kg, kMass);
  m.size_x_m = r.number("size_x_m", def.size_x_m, kLength);
  m.size_y_m = r.number("size_y_m", def.size_y_m, kLength);
  m.size_z_m = r.number("size_z_m", def.size_z_m, kLength);
  const auto& d = def.mounting_rpy_deg;
  const auto rpy = r.numbers("mounting_rpy_deg", {d[0], d[1], d[2]}, Range::between(-360.0, 360.0));
  m.mounting_rpy_deg = {rpy[0], rpy[1], rpy[2]};
  m.bracket_mass_kg = r.number("bracket_mass_kg", def.bracket_mass_kg, kMass);
  m.bracket_size_x_m = r.number("bracket_size_x_m", def.bracket_size_x_m, kLength);
  m.bracket_size_y_m = r.number("bracket_size_y_m", def.bracket_size_y_m, kLength);
  m.bracket_size_z_m = r.number("bracket_size_z_m", def.bracket_size_z_m, kLength);
  r.finish();
  return m;
}

sim::PivotSpec read_pivot(YamlReader& r) {
  const sim::PivotSpec def;
  sim::PivotSpec p;
  p.viscous_Nms_per_rad =
      r.number("viscous_Nms_per_rad", def.viscous_Nms_per_rad, Range::between(0.0, 100.0));
  p.coulomb_Nm = r.number("coulomb_Nm", def.coulomb_Nm, Range::between(0.0, 100.0));
  // Far below 1e-4 rad/s the tanh is so steep the integrator crawls through every reversal.
  p.coulomb_smoothing_rad_s =
      r.number("coulomb_smoothing_rad_s", def.coulomb_smoothing_rad_s, Range::between(1e-4, 1.0));
  p.air_drag_Nms2_per_rad2 =
      r.number("air_drag_Nms2_per_rad2", def.air_drag_Nms2_per_rad2, Range::between(0.0, 100.0));
  p.axle_radius_m = r.number("axle_radius_m", def.axle_radius_m, kLength);
  r.finish();
  return p;
}

sim::FrameSpec read_frame(YamlReader& r, double& potentiometer_radius_m) {
  const sim::FrameSpec def;
  sim::FrameSpec f;
  f.pivot_height_m = r.number("pivot_height_m", def.pivot_height_m, kLength);
  f.base_size_x_m = r.number("base_size_x_m", def.base_size_x_m, kLength);
  f.base_size_y_m = r.number("base_size_y_m", def.base_size_y_m, kLength);
  f.base_size_z_m = r.number("base_size_z_m", def.base_size_z_m, kLength);
  f.post_size_m = r.number("post_size_m", def.post_size_m, kLength);
  f.post_gap_m = r.number("post_gap_m", def.post_gap_m, kLength);
  potentiometer_radius_m =
      r.number("potentiometer_radius_m", sim::RigSpec{}.potentiometer_radius_m, kLength);
  r.finish();
  return f;
}

sim::EnvironmentSpec read_environment(YamlReader& r) {
  const sim::EnvironmentSpec def;
  sim::EnvironmentSpec e;
  // Anywhere from the Moon to Jupiter; zero would leave no pendulum.
  e.gravity_m_s2 = r.number("gravity_m_s2", def.gravity_m_s2, Range::between(1.0, 30.0));
  // A platform levelled by eye and spirit level is off by a degree or two, not tens.
  e.tilt_x_deg = r.number("tilt_x_deg", def.tilt_x_deg, Range::between(-30.0, 30.0));
  e.tilt_z_deg = r.number("tilt_z_deg", def.tilt_z_deg, Range::between(-30.0, 30.0));
  r.finish();
  return e;
}

}  // namespace

sim::RigSpec read_rig(YamlReader& r) {
  sim::RigSpec s;
  {
    YamlReader arm = r.child("arm");
    s.arm = read_arm(arm);
  }
  {
    YamlReader bob = r.child("bob");
    s.bob = read_part(bob, sim::default_bob(), false);
  }
  std::set<std::string> names{"arm", "bob", "imu_board", "imu_bracket"};
  auto weights = r.children("dead_weights");
  for (std::size_t i = 0; i < weights.size(); ++i) {
    sim::PartSpec def;
    def.name = "dead_weight_" + std::to_string(i);
    s.dead_weights.push_back(read_part(weights[i], def, true));
    if (!names.insert(s.dead_weights.back().name).second) {
      weights[i].fail("name", "'" + s.dead_weights.back().name + "' names another part");
    }
  }
  {
    YamlReader imu = r.child("imu");
    s.imu = read_imu(imu);
  }
  {
    YamlReader pivot = r.child("pivot");
    s.pivot = read_pivot(pivot);
  }
  {
    YamlReader frame = r.child("frame");
    s.frame = read_frame(frame, s.potentiometer_radius_m);
    if (!(s.frame.pivot_height_m > s.arm.length_m)) {
      std::ostringstream os;
      os << "must exceed rig.arm.length_m (" << s.arm.length_m << " m) or the arm hits the base";
      frame.fail("pivot_height_m", os.str());
    }
  }
  {
    YamlReader env = r.child("environment");
    s.environment = read_environment(env);
  }
  r.finish();
  return s;
}

sim::TrialSpec read_trial(YamlReader& r) {
  const sim::TrialSpec def;
  sim::TrialSpec t;
  t.release_deg = r.number("release_deg", def.release_deg, Range::between(-170.0, 170.0));
  t.rest_s = r.number("rest_s", def.rest_s, Range::between(0.0, 600.0));
  t.max_duration_s = r.number("max_duration_s", def.max_duration_s, up_to(600.0));
  t.stop_amplitude_deg =
      r.number("stop_amplitude_deg", def.stop_amplitude_deg, Range::between(0.0, 90.0));
  t.post_stop_s = r.number("post_stop_s", def.post_stop_s, Range::between(0.0, 600.0));
  // At least the paper logger's 200 Hz; at most 10 kHz keeps the longest trial's trace
  // (600 s + rests, 80 bytes a sample) under about 0.6 GB.
  t.internal_rate_Hz =
      r.number("internal_rate_Hz", def.internal_rate_Hz, Range::between(200.0, 10000.0));
  t.integrator_accuracy =
      r.number("integrator_accuracy", def.integrator_accuracy, Range::between(1e-10, 1e-3));
  r.finish();
  return t;
}

}  // namespace gyrorig::scene
