// The built Simbody model (sim/src/rig_build.cpp): combined mass properties against hand
// parallel-axis sums and a closed form, derived constants against their formulas, the parts and
// their decorations on the one pinned body.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "gyrorig/sim/simbody_access.hpp"
#include "sim_swing_analysis.hpp"

namespace gyrorig::sim {
namespace {

using testing::kDeg;
using testing::kPi;

// Mass, first moment (m d, along the arm) and inertia about the pivot axis, summed by hand.
struct Sums {
  double m = 0, md = 0, I = 0;
  void add(double mass, double distance, double central_zz) {
    m += mass;
    md += mass * distance;
    I += central_zz + mass * distance * distance;
  }
};

double part_zz(const PartSpec& p) {
  switch (p.shape) {
    case Shape::kBrick:
      return p.mass_kg * (p.size_x_m * p.size_x_m + p.size_y_m * p.size_y_m) / 12.0;
    case Shape::kCylinder:
      return p.axis_along_arm
                 ? p.mass_kg * (3 * p.radius_m * p.radius_m + p.length_m * p.length_m) / 12.0
                 : p.mass_kg * p.radius_m * p.radius_m / 2.0;
    case Shape::kSphere:
      return 0.4 * p.mass_kg * p.radius_m * p.radius_m;
  }
  return 0.0;
}

// A brick whose extents in the swing plane are a and b.
void add_brick(Sums& sum, double mass, double distance, double a, double b) {
  sum.add(mass, distance, mass * (a * a + b * b) / 12);
}

// Simbody sums the same terms in another order: agreement to rounding.
void expect_sums(const RigConstants& c, const Sums& sum) {
  EXPECT_NEAR(c.mass_kg, sum.m, 1e-14);
  EXPECT_NEAR(c.com_distance_m, sum.md / sum.m, 1e-14);
  EXPECT_NEAR(c.inertia_pivot_kg_m2, sum.I, 1e-14);
}

// Everything but the IMU, whose orientation the callers handle.
Sums arm_and_parts(const RigSpec& s) {
  Sums sum;
  const ArmSpec& a = s.arm;
  const double span = a.length_m + a.overhang_m;
  const double ma = a.mass_kg ? *a.mass_kg : a.density_kg_m3 * span * a.width_m * a.thickness_m;
  sum.add(ma, (a.length_m - a.overhang_m) / 2, ma * (span * span + a.width_m * a.width_m) / 12);
  sum.add(s.bob.mass_kg, s.bob.distance_m, part_zz(s.bob));
  for (const PartSpec& p : s.dead_weights) sum.add(p.mass_kg, p.distance_m, part_zz(p));
  return sum;
}

TEST(RigBuild, DefaultRigMassPropertiesMatchParallelAxisSums) {
  const RigSpec s;
  Sums sum = arm_and_parts(s);
  // Default mounting: I_x = -x_B, I_y = z_B, I_z = y_B, so the board's in-plane extents are
  // size_x (along x_B) and size_z (along y_B); the bracket sits below the board along -I_z,
  // i.e. further down the arm.
  const ImuSpec& m = s.imu;
  add_brick(sum, m.mass_kg, m.distance_m, m.size_x_m, m.size_z_m);
  add_brick(sum, m.bracket_mass_kg, m.distance_m + (m.size_z_m + m.bracket_size_z_m) / 2,
            m.bracket_size_x_m, m.bracket_size_z_m);
  const RigModel model(s);
  const RigConstants& c = model.constants();
  expect_sums(c, sum);
  // The numbers the scene files quote.
  EXPECT_NEAR(c.mass_kg, 0.7847, 1e-4);
  EXPECT_NEAR(c.omega_n_rad_s, 4.783, 1e-3);
}

TEST(RigBuild, EveryShapeAndMountingSumsByHand) {
  RigSpec s;
  s.arm.mass_kg = 0.3;  // overrides the density
  s.bob.shape = Shape::kSphere;
  s.bob.radius_m = 0.035;
  PartSpec brick;
  brick.shape = Shape::kBrick;
  brick.size_x_m = 0.04, brick.size_y_m = 0.02, brick.size_z_m = 0.016;
  brick.mass_kg = 0.1, brick.distance_m = 0.49, brick.offset_z_m = 0.011;
  PartSpec rod;  // along the arm, above the pivot: a counterweight
  rod.shape = Shape::kCylinder, rod.axis_along_arm = true;
  rod.radius_m = 0.01, rod.length_m = 0.05, rod.mass_kg = 0.07, rod.distance_m = -0.02;
  PartSpec disc;
  disc.radius_m = 0.02, disc.length_m = 0.01, disc.mass_kg = 0.09, disc.distance_m = 0.3;
  disc.offset_z_m = -0.01;
  s.dead_weights = {brick, rod, disc};
  s.imu.mounting_rpy_deg = {0, 0, 0};  // board axes = B's: in-plane extents x and y
  Sums sum = arm_and_parts(s);
  const ImuSpec& m = s.imu;
  add_brick(sum, m.mass_kg, m.distance_m, m.size_x_m, m.size_y_m);
  // Below the board along -z_B: same distance along the arm.
  add_brick(sum, m.bracket_mass_kg, m.distance_m, m.bracket_size_x_m, m.bracket_size_y_m);
  expect_sums(RigModel(s).constants(), sum);
}

TEST(RigBuild, ConstantsFollowTheirFormulas) {
  RigSpec s;
  s.pivot.viscous_Nms_per_rad = 0.02;
  s.environment.gravity_m_s2 = 9.7;
  s.environment.tilt_x_deg = 2.0;
  s.environment.tilt_z_deg = -1.25;
  const RigModel model(s);
  const RigConstants& c = model.constants();
  // Rotating the rig by tilt_x about x then tilt_z about its own z leaves g cos(tilt_x) in
  // the swing plane and moves the rest angle by -tilt_z (docs/physics.md).
  const double g = 9.7 * std::cos(2.0 * kDeg);
  EXPECT_NEAR(c.gravity_effective_m_s2, g, 1e-13);
  EXPECT_NEAR(c.rest_angle_deg, 1.25, 1e-12);
  const double wn = std::sqrt(c.mass_kg * g * c.com_distance_m / c.inertia_pivot_kg_m2);
  EXPECT_NEAR(c.omega_n_rad_s, wn, 1e-13);
  EXPECT_NEAR(c.zeta, 0.02 / (2 * wn * c.inertia_pivot_kg_m2), 1e-15);
  EXPECT_NEAR(c.damped_period_s, 2 * kPi / (wn * std::sqrt(1 - c.zeta * c.zeta)), 1e-13);
}

TEST(RigBuild, DeadWeightsAtTheEndLowerZetaAsTheFormulasPredict) {
  RigSpec plain;
  RigSpec dead = plain;
  PartSpec w;
  w.radius_m = 0.02, w.length_m = 0.01, w.mass_kg = 0.2, w.distance_m = 0.49;
  dead.dead_weights = {w};
  const RigConstants a = RigModel(plain).constants();
  const RigConstants b = RigModel(dead).constants();
  // Adding m_w at d_w: m g d grows by m_w g d_w, I by m_w (r^2 / 2 + d_w^2).
  const double g = plain.environment.gravity_m_s2;
  const double mgd = a.mass_kg * g * a.com_distance_m + w.mass_kg * g * w.distance_m;
  const double I = a.inertia_pivot_kg_m2 + part_zz(w) + w.mass_kg * w.distance_m * w.distance_m;
  const double c = plain.pivot.viscous_Nms_per_rad;
  EXPECT_NEAR(b.omega_n_rad_s, std::sqrt(mgd / I), 1e-13);
  EXPECT_NEAR(b.zeta, c / (2 * std::sqrt(mgd * I)), 1e-15);
  EXPECT_LT(b.zeta, a.zeta);
  // At the end of the arm, below the centre of percussion, they slow the swing down.
  EXPECT_LT(b.omega_n_rad_s, a.omega_n_rad_s);
}

// A thin rod (the arm) and point masses (tiny spheres, a board and bracket of 1 nm) off the
// swing plane: the lumped body's whole inertia tensor about the pivot in closed form,
// sum of m (|p|^2 1 - p p^T) plus the rod's m (L^2 + w^2) / 12 about its centre.
TEST(RigBuild, TheLumpedBodyHasTheClosedFormInertiaOfARodAndPointMasses) {
  RigSpec s;
  s.arm.mass_kg = 0.3, s.arm.length_m = 0.5, s.arm.overhang_m = 0.1;
  s.arm.width_m = 1e-6, s.arm.thickness_m = 1e-6;
  const double tiny = 1e-9;
  auto point = [&](double mass, double d, double z) {
    PartSpec p;
    p.shape = Shape::kSphere, p.radius_m = tiny, p.mass_kg = mass, p.distance_m = d;
    p.offset_z_m = z;
    return p;
  };
  s.bob = point(0.2, 0.45, 0.0);
  s.dead_weights = {point(0.1, 0.3, 0.02), point(0.05, -0.08, -0.015)};
  s.imu.mass_kg = 0.01, s.imu.bracket_mass_kg = 0.02, s.imu.distance_m = 0.25;
  s.imu.offset_z_m = 0.01;
  s.imu.size_x_m = s.imu.size_y_m = s.imu.size_z_m = tiny;
  s.imu.bracket_size_x_m = s.imu.bracket_size_y_m = s.imu.bracket_size_z_m = tiny;
  struct Point {
    double m, y, z;
  };
  // The default mounting has z_I = +y_B: the bracket sits its 1 nm further down the arm.
  const std::vector<Point> points{{0.2, -0.45, 0.0},
                                  {0.1, -0.3, 0.02},
                                  {0.05, 0.08, -0.015},
                                  {0.01, -0.25, 0.01},
                                  {0.02, -0.25 - tiny, 0.01}};
  const double L = 0.6, yc = (0.1 - 0.5) / 2, mr = 0.3;
  double m = mr, my = mr * yc, mz = 0.0;
  double Ixx = mr * (L * L / 12 + yc * yc), Iyy = 0.0, Izz = Ixx, Iyz = 0.0;
  for (const Point& p : points) {
    m += p.m, my += p.m * p.y, mz += p.m * p.z;
    Ixx += p.m * (p.y * p.y + p.z * p.z);
    Iyy += p.m * p.z * p.z;
    Izz += p.m * p.y * p.y;
    Iyz -= p.m * p.y * p.z;  // the tensor's element, -sum m y z
  }
  const RigModel model(s);
  ASSERT_EQ(simbody_matter(model).getNumBodies(), 2);  // ground and the pendulum
  const SimTK::MassProperties mp = simbody_arm(model).getBodyMassProperties(state_at(model, 0.0));
  EXPECT_NEAR(mp.getMass(), m, 1e-15);
  EXPECT_NEAR(mp.getMassCenter()[0], 0.0, 1e-15);
  EXPECT_NEAR(mp.getMassCenter()[1], my / m, 1e-15);
  EXPECT_NEAR(mp.getMassCenter()[2], mz / m, 1e-15);
  const SimTK::Inertia I = mp.getInertia();
  // The 1e-6 m cross-section and 1e-9 m points add at most 1e-13 kg m^2.
  EXPECT_NEAR(I.getMoments()[0], Ixx, 1e-13);
  EXPECT_NEAR(I.getMoments()[1], Iyy, 1e-13);
  EXPECT_NEAR(I.getMoments()[2], Izz, 1e-13);
  EXPECT_NEAR(I.getProducts()[0], 0.0, 1e-15);  // xy
  EXPECT_NEAR(I.getProducts()[1], 0.0, 1e-15);  // xz
  EXPECT_NEAR(I.getProducts()[2], Iyz, 1e-15);  // yz
  EXPECT_NEAR(model.constants().inertia_pivot_kg_m2, Izz, 1e-13);
}

TEST(RigBuild, EveryPartIsPlacedOnTheOnePinnedBodyWithItsDecoration) {
  RigSpec s;
  PartSpec w;
  w.name = "end_weight";
  w.radius_m = 0.02, w.length_m = 0.01, w.mass_kg = 0.2, w.distance_m = 0.49;
  s.dead_weights = {w};
  const RigModel model(s, -35.0);
  const auto& parts = simbody_parts(model);
  std::vector<std::string> names;
  for (const auto& p : parts) names.push_back(p.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"arm", "bob", "end_weight", "imu_board", "imu_bracket"}));
  const auto& matter = simbody_matter(model);
  // Welded parts are one rigid body for the dynamics: one mobilized body besides ground.
  EXPECT_EQ(matter.getNumBodies(), 2);
  EXPECT_EQ(simbody_arm(model).getNumU(state_at(model, 0.0)), 1);
  for (const auto& p : parts) EXPECT_EQ(p.body, simbody_arm(model).getMobilizedBodyIndex());
  // The board's frame is where the IMU kinematics put it.
  const ImuGeometry& imu = model.imu_geometry();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(parts[3].X_BP.p()[i], imu.p_BI_m[static_cast<std::size_t>(i)]);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(parts[3].X_BP.R()[i][j], imu.R_BI[static_cast<std::size_t>(3 * i + j)]);
    }
  }

  const double theta = 0.4;
  const SimTK::State state = state_at(model, theta, 1.5);
  SimTK::Array_<SimTK::DecorativeGeometry> geometry;
  for (int st = 0; st <= static_cast<int>(state.getSystemStage()); ++st) {
    simbody_system(model).calcDecorativeGeometryAndAppend(state, SimTK::Stage(st), geometry);
  }
  // Ground: base, two posts, axle, potentiometer, stopper pin and stand; then one decoration
  // per part on the pendulum, in the parts' order.
  ASSERT_EQ(geometry.size(), 7u + parts.size());
  const int arm_id = static_cast<int>(simbody_arm(model).getMobilizedBodyIndex());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& g = geometry[static_cast<unsigned>(7 + i)];
    EXPECT_EQ(g.getBodyId(), arm_id) << parts[i].name;
    // Each decoration is centred on its part's frame, so it lands where the part is.
    const SimTK::Vec3 p = (simbody_arm(model).getBodyTransform(state) * g.getTransform()).p();
    const SimTK::Vec3 want = part_pose(model, parts[i], state).p();
    EXPECT_LT((p - want).norm(), 1e-15) << parts[i].name;
  }
  // The bob's disc centre, turned with the arm to R(theta) (0, -d, 0) in ground.
  const SimTK::Vec3 bob = part_pose(model, parts[1], state).p();
  EXPECT_NEAR(bob[0], s.bob.distance_m * std::sin(theta), 1e-15);
  EXPECT_NEAR(bob[1], -s.bob.distance_m * std::cos(theta), 1e-15);
}

TEST(RigBuild, RejectsWhatThePhysicsCannotBuild) {
  RigSpec s;
  s.bob.mass_kg = 0.0;
  EXPECT_THROW(RigModel{s}, std::invalid_argument);
  s = RigSpec{};
  s.arm.width_m = -0.01;
  EXPECT_THROW(RigModel{s}, std::invalid_argument);
  s = RigSpec{};
  s.pivot.coulomb_Nm = -1e-3;
  EXPECT_THROW(RigModel{s}, std::invalid_argument);
  s = RigSpec{};
  s.imu.mounting_rpy_deg[1] = std::nan("");
  EXPECT_THROW(RigModel{s}, std::invalid_argument);
  s = RigSpec{};
  s.environment.tilt_x_deg = 90.0;
  EXPECT_THROW(RigModel{s}, std::invalid_argument);
}

}  // namespace
}  // namespace gyrorig::sim
