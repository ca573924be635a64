// Builds the rig's Simbody system from a RigSpec: the arm and its parts lumped into one pinned
// body, gravity, losses, decorations, and reads back the mass properties (docs/physics.md).
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "gyrorig/core/units.hpp"
#include "pivot_losses.hpp"
#include "rig_model_impl.hpp"

namespace gyrorig::sim {

namespace {

using core::kPi;
constexpr double kDeg = kPi / 180.0;

void require_positive(double v, const std::string& what) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument("rig: " + what + " must be a finite number > 0, got " +
                                std::to_string(v));
  }
}
void require_non_negative(double v, const std::string& what) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument("rig: " + what + " must be a finite number >= 0, got " +
                                std::to_string(v));
  }
}
void require_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw std::invalid_argument("rig: " + what + " must be finite");
}

SimTK::Vec3 rgb(const std::array<double, 3>& c) { return {c[0], c[1], c[2]}; }

// Cylinders in Simbody's decorations and unit inertias are along y; a part's cylinder is
// along the pivot axis (z) unless axis_along_arm.
const SimTK::Rotation kYtoZ(kPi / 2.0, SimTK::XAxis);

void validate_part(const PartSpec& p, const std::string& what) {
  require_positive(p.mass_kg, what + ".mass_kg");
  require_finite(p.distance_m, what + ".distance_m");
  require_finite(p.offset_z_m, what + ".offset_z_m");
  switch (p.shape) {
    case Shape::kBrick:
      require_positive(p.size_x_m, what + ".size_x_m");
      require_positive(p.size_y_m, what + ".size_y_m");
      require_positive(p.size_z_m, what + ".size_z_m");
      break;
    case Shape::kCylinder:
      require_positive(p.radius_m, what + ".radius_m");
      require_positive(p.length_m, what + ".length_m");
      break;
    case Shape::kSphere:
      require_positive(p.radius_m, what + ".radius_m");
      break;
  }
}

void validate(const RigSpec& s) {
  require_positive(s.arm.length_m, "arm.length_m");
  require_non_negative(s.arm.overhang_m, "arm.overhang_m");
  require_positive(s.arm.width_m, "arm.width_m");
  require_positive(s.arm.thickness_m, "arm.thickness_m");
  if (s.arm.mass_kg) {
    require_positive(*s.arm.mass_kg, "arm.mass_kg");
  } else {
    require_positive(s.arm.density_kg_m3, "arm.density_kg_m3");
  }
  validate_part(s.bob, "bob");
  for (std::size_t i = 0; i < s.dead_weights.size(); ++i) {
    validate_part(s.dead_weights[i], "dead_weights[" + std::to_string(i) + "]");
  }
  require_positive(s.imu.mass_kg, "imu.mass_kg");
  require_positive(s.imu.size_x_m, "imu.size_x_m");
  require_positive(s.imu.size_y_m, "imu.size_y_m");
  require_positive(s.imu.size_z_m, "imu.size_z_m");
  require_positive(s.imu.bracket_mass_kg, "imu.bracket_mass_kg");
  require_positive(s.imu.bracket_size_x_m, "imu.bracket_size_x_m");
  require_positive(s.imu.bracket_size_y_m, "imu.bracket_size_y_m");
  require_positive(s.imu.bracket_size_z_m, "imu.bracket_size_z_m");
  require_finite(s.imu.distance_m, "imu.distance_m");
  require_finite(s.imu.offset_z_m, "imu.offset_z_m");
  for (double a : s.imu.mounting_rpy_deg) require_finite(a, "imu.mounting_rpy_deg");
  require_non_negative(s.pivot.viscous_Nms_per_rad, "pivot.viscous_Nms_per_rad");
  require_non_negative(s.pivot.coulomb_Nm, "pivot.coulomb_Nm");
  require_non_negative(s.pivot.air_drag_Nms2_per_rad2, "pivot.air_drag_Nms2_per_rad2");
  require_positive(s.environment.gravity_m_s2, "environment.gravity_m_s2");
  if (!(std::abs(s.environment.tilt_x_deg) < 90.0) ||
      !(std::abs(s.environment.tilt_z_deg) < 90.0)) {
    throw std::invalid_argument("rig: environment tilts must be within (-90, 90) degrees");
  }
}

// A part's mass properties about its own centre (its body origin) and its decoration.
struct Solid {
  SimTK::UnitInertia unit_inertia;
  SimTK::DecorativeGeometry geometry;
};

Solid solid_of(const PartSpec& p) {
  switch (p.shape) {
    case Shape::kBrick: {
      const SimTK::Vec3 h(p.size_x_m / 2, p.size_y_m / 2, p.size_z_m / 2);
      return {SimTK::UnitInertia::brick(h), SimTK::DecorativeBrick(h)};
    }
    case Shape::kCylinder: {
      const double hl = p.length_m / 2;
      SimTK::DecorativeCylinder c(p.radius_m, hl);
      if (p.axis_along_arm) return {SimTK::UnitInertia::cylinderAlongY(p.radius_m, hl), c};
      c.setTransform(SimTK::Transform(kYtoZ));
      return {SimTK::UnitInertia::cylinderAlongZ(p.radius_m, hl), c};
    }
    case Shape::kSphere:
      return {SimTK::UnitInertia::sphere(p.radius_m), SimTK::DecorativeSphere(p.radius_m)};
  }
  throw std::logic_error("unknown shape");
}

// Ground decorations: the frame the pendulum hangs in. Colours and the few sizes the spec
// does not carry are drawing choices only (no dynamics).
void decorate_ground(SimTK::MobilizedBody& ground, const RigSpec& s, double stopper_rad) {
  const FrameSpec& f = s.frame;
  const SimTK::Vec3 base_rgb(0.45, 0.33, 0.22), post_rgb(0.30, 0.30, 0.32);
  const double h = f.pivot_height_m;
  ground.addBodyDecoration(
      SimTK::Vec3(0, -h - f.base_size_y_m / 2, 0),
      SimTK::DecorativeBrick(
          SimTK::Vec3(f.base_size_x_m / 2, f.base_size_y_m / 2, f.base_size_z_m / 2))
          .setColor(base_rgb));
  // Posts in front of and behind the arm, from the base up past the axle.
  const double top = 1.5 * f.post_size_m;
  const double post_z = f.post_gap_m / 2 + f.post_size_m / 2;
  for (double side : {-1.0, 1.0}) {
    ground.addBodyDecoration(
        SimTK::Vec3(0, (top - h) / 2, side * post_z),
        SimTK::DecorativeBrick(SimTK::Vec3(f.post_size_m / 2, (top + h) / 2, f.post_size_m / 2))
            .setColor(post_rgb));
  }
  // The axle spans both posts on the pivot axis.
  ground.addBodyDecoration(
      SimTK::Transform(kYtoZ),
      SimTK::DecorativeCylinder(s.pivot.axle_radius_m, post_z + f.post_size_m / 2)
          .setColor(SimTK::Vec3(0.8, 0.8, 0.82)));
  // The potentiometer housing, on the axle behind the back post.
  const double pot_len = 0.02;
  ground.addBodyDecoration(
      SimTK::Transform(kYtoZ, SimTK::Vec3(0, 0, -(post_z + f.post_size_m / 2 + pot_len / 2))),
      SimTK::DecorativeCylinder(s.potentiometer_radius_m, pot_len / 2)
          .setColor(SimTK::Vec3(0.15, 0.25, 0.55)));
  // The stopper: a pin along z beside the arm at the release angle, on the side away from
  // rest (the arm is held against it, then let go), carried by a small stand from the base.
  const double pin_r = 0.006, r = 0.4 * s.arm.length_m;
  const double side = stopper_rad < 0 ? -1.0 : 1.0;  // towards larger |theta|
  const double perp = s.arm.width_m / 2 + pin_r;
  const SimTK::Vec3 along(std::sin(stopper_rad), -std::cos(stopper_rad), 0);
  const SimTK::Vec3 dtheta(std::cos(stopper_rad), std::sin(stopper_rad), 0);
  const SimTK::Vec3 pin = r * along + side * perp * dtheta;
  const double pin_back = -f.post_gap_m / 4, pin_front = s.arm.thickness_m / 2 + 0.002;
  const SimTK::Vec3 stop_rgb(0.65, 0.12, 0.10);
  ground.addBodyDecoration(
      SimTK::Transform(kYtoZ, SimTK::Vec3(pin[0], pin[1], (pin_back + pin_front) / 2)),
      SimTK::DecorativeCylinder(pin_r, (pin_front - pin_back) / 2).setColor(stop_rgb));
  const double stand = 0.012;
  ground.addBodyDecoration(
      SimTK::Vec3(pin[0], (pin[1] - h) / 2, pin_back - stand / 2),
      SimTK::DecorativeBrick(SimTK::Vec3(stand / 2, (pin[1] + h) / 2 + pin_r, stand / 2))
          .setColor(stop_rgb));
}

// Gravity: the rig frame G is rotated from true level by tilt_x about x, then tilt_z about
// its own z (R_WG = Rx * Rz), so in G gravity is R_WG^T (0, -g, 0). This makes the rest
// angle exactly -tilt_z and the in-plane gravity g cos(tilt_x) (docs/physics.md).
SimTK::Vec3 gravity_in_rig_frame(const EnvironmentSpec& e) {
  const SimTK::Rotation R_WG(SimTK::BodyRotationSequence, e.tilt_x_deg * kDeg, SimTK::XAxis,
                             e.tilt_z_deg * kDeg, SimTK::ZAxis);
  return ~R_WG * SimTK::Vec3(0, -e.gravity_m_s2, 0);
}

// The arm and every part welded to it, lumped into the one body the pin carries: welded
// parts move as one rigid body, so their combined mass properties give the same dynamics,
// and the recursions the integrator runs a few thousand times a trial then visit one body
// instead of one per part. Each part keeps its name, its placement X_BP on the arm and its
// decoration there, so the drawing and the board's frame are what they were.
class ArmLump {
 public:
  ArmLump() : inertia_B_(0.0) {}

  // A part of `mass` whose centre is its frame P's origin, with unit inertia `unit` in P.
  void add(const std::string& name, double mass, const SimTK::UnitInertia& unit,
           const SimTK::DecorativeGeometry& geometry, const SimTK::Transform& X_BP) {
    // Simbody's arithmetic: the part's inertia re-expressed in B, then shifted from its centre
    // to B's origin (the pivot) by the parallel-axis theorem.
    const SimTK::MassProperties in_B =
        SimTK::MassProperties(mass, SimTK::Vec3(0), unit).calcTransformedMassProps(~X_BP);
    mass_kg_ += mass;
    moment_kg_m_ += mass * in_B.getMassCenter();
    inertia_B_ += in_B.getInertia();
    SimTK::DecorativeGeometry g = geometry;
    g.setTransform(X_BP * geometry.getTransform());
    decorations_.push_back(g);
    parts_.push_back({name, X_BP});
  }

  // The lumped body, its origin and frame B on the pivot axis.
  SimTK::Body::Rigid body() const {
    SimTK::Body::Rigid b(SimTK::MassProperties(mass_kg_, moment_kg_m_ / mass_kg_, inertia_B_));
    for (const SimTK::DecorativeGeometry& g : decorations_) b.addDecoration(SimTK::Transform(), g);
    return b;
  }

  // Every part on the body with index `arm`, in the order added.
  std::vector<SimbodyPart> parts_on(SimTK::MobilizedBodyIndex arm) const {
    std::vector<SimbodyPart> out;
    for (const Placed& p : parts_) out.push_back({p.name, arm, p.X_BP});
    return out;
  }

 private:
  struct Placed {
    std::string name;
    SimTK::Transform X_BP;
  };
  double mass_kg_ = 0.0;
  SimTK::Vec3 moment_kg_m_{0.0};
  SimTK::Inertia inertia_B_;
  std::vector<SimTK::DecorativeGeometry> decorations_;
  std::vector<Placed> parts_;
};

// The arm: a bar from overhang_m above the pivot to length_m below it. B is on the pivot axis,
// so that the parts and the IMU can be placed from the spec's distances; the bar's own frame
// is at its centre, B's orientation.
void add_arm(ArmLump& lump, const ArmSpec& a) {
  const double span = a.length_m + a.overhang_m;
  const double arm_mass =
      a.mass_kg ? *a.mass_kg : a.density_kg_m3 * span * a.width_m * a.thickness_m;
  const SimTK::Vec3 arm_half(a.width_m / 2, span / 2, a.thickness_m / 2);
  const SimTK::Vec3 arm_centre(0, (a.overhang_m - a.length_m) / 2, 0);
  lump.add("arm", arm_mass, SimTK::UnitInertia::brick(arm_half),
           SimTK::DecorativeBrick(arm_half).setColor(rgb(a.color_rgb)),
           SimTK::Transform(arm_centre));
}

void add_part(ArmLump& lump, const PartSpec& p, const std::string& name) {
  Solid solid = solid_of(p);
  solid.geometry.setColor(rgb(p.color_rgb));
  lump.add(name, p.mass_kg, solid.unit_inertia, solid.geometry,
           SimTK::Transform(SimTK::Vec3(0, -p.distance_m, p.offset_z_m)));
}

// The bob first, then the dead weights in the spec's order: the part list (and so the
// decorations' order) follows it.
void add_parts(ArmLump& lump, const RigSpec& s) {
  add_part(lump, s.bob, "bob");
  for (std::size_t i = 0; i < s.dead_weights.size(); ++i) {
    const PartSpec& p = s.dead_weights[i];
    add_part(lump, p, p.name.empty() ? "dead_weight_" + std::to_string(i) : p.name);
  }
}

// The board and, behind it, its bracket. Returns the board's placement X_BI on the arm,
// which the exact kinematic relation needs (imu_kinematics.hpp).
SimTK::Transform add_imu(ArmLump& lump, const ImuSpec& m) {
  const SimTK::Rotation R_BI(SimTK::BodyRotationSequence, m.mounting_rpy_deg[0] * kDeg,
                             SimTK::XAxis, m.mounting_rpy_deg[1] * kDeg, SimTK::YAxis,
                             m.mounting_rpy_deg[2] * kDeg, SimTK::ZAxis);
  const SimTK::Vec3 p_BI(0, -m.distance_m, m.offset_z_m);
  const SimTK::Vec3 board_half(m.size_x_m / 2, m.size_y_m / 2, m.size_z_m / 2);
  lump.add("imu_board", m.mass_kg, SimTK::UnitInertia::brick(board_half),
           SimTK::DecorativeBrick(board_half).setColor(SimTK::Vec3(0.05, 0.45, 0.15)),
           SimTK::Transform(R_BI, p_BI));
  const SimTK::Vec3 bracket_half(m.bracket_size_x_m / 2, m.bracket_size_y_m / 2,
                                 m.bracket_size_z_m / 2);
  const SimTK::Vec3 p_IK(0, 0, -(m.size_z_m / 2 + m.bracket_size_z_m / 2));
  lump.add("imu_bracket", m.bracket_mass_kg, SimTK::UnitInertia::brick(bracket_half),
           SimTK::DecorativeBrick(bracket_half).setColor(SimTK::Vec3(0.55, 0.56, 0.58)),
           SimTK::Transform(R_BI, p_BI + R_BI * p_IK));
  return SimTK::Transform(R_BI, p_BI);
}

ImuGeometry imu_geometry_of(const SimTK::Transform& X_BI, const SimTK::Vec3& gravity_G) {
  ImuGeometry imu;
  for (int i = 0; i < 3; ++i) {
    imu.p_BI_m[i] = X_BI.p()[i];
    imu.gravity_G_m_s2[i] = gravity_G[i];
    for (int j = 0; j < 3; ++j) imu.R_BI[3 * i + j] = X_BI.R()[i][j];
  }
  return imu;
}

// The totals are read back from Simbody rather than taken from the lump, so they are exactly
// what the integrator swings. Needs the topology realized.
RigConstants combined_constants(const SimTK::MultibodySystem& system,
                                const SimTK::SimbodyMatterSubsystem& matter,
                                const SimTK::Vec3& gravity_G, const PivotSpec& pivot) {
  // At theta = 0, where B = G.
  SimTK::State state = system.getDefaultState();
  system.realize(state, SimTK::Stage::Position);
  const SimTK::MassProperties mp = matter.calcSystemMassPropertiesInGround(state);
  const SimTK::Vec3 com = mp.getMassCenter();
  RigConstants c;
  c.mass_kg = mp.getMass();
  c.com_distance_m = std::hypot(com[0], com[1]);
  c.inertia_pivot_kg_m2 = mp.getInertia().getMoments()[2];
  c.gravity_effective_m_s2 = std::hypot(gravity_G[0], gravity_G[1]);
  if (!(c.com_distance_m > 1e-9)) {
    throw std::invalid_argument("rig: the centre of mass lies on the pivot axis: no pendulum");
  }
  c.omega_n_rad_s =
      std::sqrt(c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m / c.inertia_pivot_kg_m2);
  c.zeta = pivot.viscous_Nms_per_rad / (2.0 * c.omega_n_rad_s * c.inertia_pivot_kg_m2);
  c.damped_period_s = c.zeta < 1.0
                          ? 2.0 * kPi / (c.omega_n_rad_s * std::sqrt(1.0 - c.zeta * c.zeta))
                          : std::numeric_limits<double>::infinity();
  // At rest the centre of mass hangs along the in-plane gravity: theta + phi_com = phi_g,
  // with angles measured like theta (from -y, counter-clockwise).
  const double phi_g = std::atan2(gravity_G[0], -gravity_G[1]);
  const double phi_com = std::atan2(com[0], -com[1]);
  c.rest_angle_deg = (phi_g - phi_com) / kDeg;
  return c;
}

}  // namespace

// The steps' order fixes the mobilized body and force indices, and so every number the
// rig produces: keep it.
RigModel::Impl::Impl(const RigSpec& s, double stopper) : spec(s), stopper_deg(stopper) {
  validate(s);
  require_finite(stopper_deg, "stopper angle");
  matter.setShowDefaultGeometry(false);

  gravity_G = gravity_in_rig_frame(s.environment);
  SimTK::Force::Gravity(forces, matter, gravity_G);

  ArmLump lump;
  add_arm(lump, s.arm);
  add_parts(lump, s);
  const SimTK::Transform X_BI = add_imu(lump, s.imu);
  // The pin's frames coincide at theta = 0.
  SimTK::MobilizedBody::Pin arm(matter.Ground(), SimTK::Transform(), lump.body(),
                                SimTK::Transform());
  arm_index = arm.getMobilizedBodyIndex();
  parts = lump.parts_on(arm_index);

  coulomb = add_pivot_losses(forces, arm, s.pivot);
  decorate_ground(matter.updGround(), s, stopper_deg * kDeg);

  system.realizeTopology();
  imu = imu_geometry_of(X_BI, gravity_G);
  constants = combined_constants(system, matter, gravity_G, s.pivot);
}

}  // namespace gyrorig::sim
