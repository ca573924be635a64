#include "gyrorig/renders/rig_scene.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>

#include "gyrorig/renders/decoration_walk.hpp"
#include "gyrorig/sim/simbody_access.hpp"

namespace gyrorig::renders {

namespace {

// How far a marker sits in front of the surface under it: a printed sticker's thickness.
constexpr double kStickerGap_m = 0.0005;

Pose to_pose(const SimTK::Transform& X) {
  Pose out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.R[3 * i + j] = X.R()[i][j];
    out.p[static_cast<std::size_t>(i)] = X.p()[i];
  }
  return out;
}

Pose inverse(const Pose& X) {
  Pose out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.R[3 * i + j] = X.R[3 * j + i];
  }
  const Vec3 q = out.rotate(X.p);
  out.p = {-q[0], -q[1], -q[2]};
  return out;
}

Pose translation(const Vec3& p) {
  Pose out;
  out.p = p;
  return out;
}

struct Box {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
  void add(const Vec3& p) {
    for (std::size_t i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  }
};

// The item's extent in its own (scaled) frame D, as the corners of a box; none for lines,
// points and frames, which are too thin to carry a marker.
std::optional<Box> local_box(const FrameItem& it) {
  const Vec3& d = it.dims;
  Box b;
  auto sym = [&](double x, double y, double z) {
    b.add({-x, -y, -z});
    b.add({x, y, z});
  };
  switch (it.kind) {
    case ShapeKind::kBrick:
    case ShapeKind::kEllipsoid:
      sym(d[0], d[1], d[2]);
      break;
    case ShapeKind::kCylinder:
      sym(d[0], d[1], d[0]);
      break;
    case ShapeKind::kCircle:
      sym(d[0], d[0], 0.0);
      break;
    case ShapeKind::kCone:
      b.add({-d[0], 0.0, -d[0]});
      b.add({d[0], d[1], d[0]});
      break;
    case ShapeKind::kTorus:
      sym(d[0] + d[1], d[0] + d[1], d[1]);
      break;
    case ShapeKind::kMesh:
      if (!it.mesh || it.mesh->vertices.empty()) return std::nullopt;
      for (const Vec3& v : it.mesh->vertices) b.add(v);
      break;
    default:
      return std::nullopt;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    b.lo[i] *= it.scale[i];
    b.hi[i] *= it.scale[i];
  }
  return b;
}

// The item's bounding box in frame F, given X_FG.
std::optional<Box> box_in(const FrameItem& it, const Pose& X_FG) {
  const auto local = local_box(it);
  if (!local) return std::nullopt;
  const Pose X_FD = X_FG * it.X_GD;
  Box out;
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner{(c & 1) ? local->hi[0] : local->lo[0], (c & 2) ? local->hi[1] : local->lo[1],
                      (c & 4) ? local->hi[2] : local->lo[2]};
    out.add(X_FD.apply(corner));
  }
  return out;
}

// The frontmost z (in B) of the items whose box covers the point (x, y) of B's x-y plane.
double front_z(const FrameScene& scene, const Pose& X_BG, double x, double y, bool arm_only) {
  double z = -std::numeric_limits<double>::infinity();
  for (const FrameItem& it : scene.items) {
    if (arm_only && it.body == 0) continue;
    const auto b = box_in(it, X_BG);
    if (b && b->lo[0] <= x && x <= b->hi[0] && b->lo[1] <= y && y <= b->hi[1]) {
      z = std::max(z, b->hi[2]);
    }
  }
  return z;
}

FrameItem marker_disc(const Pose& X_GB, const Vec3& p_B, double radius_m, const Vec3& rgb) {
  FrameItem it;
  it.kind = ShapeKind::kCircle;
  it.body = -1;
  it.X_GD = X_GB * translation(p_B);
  it.dims = {radius_m, 0.0, 0.0};
  it.color_rgb = rgb;
  it.color_given = true;
  it.unlit = true;  // retro-reflective or back-lit: the same colour in every pose
  return it;
}

// The IMU-5DOF breakout's two packages on the board's free face (+z of the board frame I;
// the bracket is on -z): the gyro (IDG-300/500, 6 x 6 x 1.5 mm QFN) and the accelerometer
// (ADXL330/335, 4 x 4 x 1.45 mm LFCSP). Placement on the board is assumed. Purely drawn.
void add_board_chips(const sim::RigModel& model, const SimTK::State& state, FrameScene& out) {
  for (const sim::SimbodyPart& part : sim::simbody_parts(model)) {
    if (part.name != "imu_board") continue;
    const Pose X_GI = to_pose(sim::part_pose(model, part, state));
    const sim::ImuSpec& imu = model.spec().imu;
    struct Chip {
      double size_m, height_m, x_frac;
    };
    for (const Chip& c : {Chip{0.006, 0.0015, -0.2}, Chip{0.004, 0.00145, 0.25}}) {
      FrameItem it;
      it.kind = ShapeKind::kBrick;
      it.body = -1;
      it.X_GD =
          X_GI * translation({c.x_frac * imu.size_x_m, 0.0, imu.size_z_m / 2 + c.height_m / 2});
      it.dims = {c.size_m / 2, c.size_m / 2, c.height_m / 2};
      it.color_rgb = {0.09, 0.09, 0.10};
      it.color_given = true;
      out.items.push_back(it);
    }
  }
}

}  // namespace

RigDrawing::RigDrawing(const sim::RigModel& model, const CameraSpec& camera)
    : model_(model), camera_(camera) {
  const MarkerSpec& m = camera.markers;
  if (!(m.radius_m > 0.0) || !(m.arm_distance_m > 0.0)) {
    throw std::invalid_argument("renders: marker radius and arm distance must be positive");
  }
  const SimTK::State s0 = sim::state_at(model, 0.0);
  const FrameScene scene = walk_decorations(sim::simbody_system(model), s0);
  const Pose X_BG = inverse(to_pose(sim::simbody_arm(model).getBodyTransform(s0)));
  const double d = m.arm_distance_m;
  double z_arm = 0.0, z_pivot = 0.0;
  if (m.arm_offset_z_m) {
    z_arm = *m.arm_offset_z_m;
  } else {
    const double z = front_z(scene, X_BG, 0.0, -d, true);
    if (!(z > -std::numeric_limits<double>::infinity())) {
      throw std::invalid_argument(
          "renders: camera.markers.arm_distance_m puts the arm marker "
          "off the arm; give arm_offset_z_m or a distance on the arm");
    }
    z_arm = z + kStickerGap_m;
  }
  if (m.pivot_offset_z_m) {
    z_pivot = *m.pivot_offset_z_m;
  } else {
    const double z = front_z(scene, X_BG, 0.0, 0.0, false);
    z_pivot = (z > -std::numeric_limits<double>::infinity() ? z : 0.0) + kStickerGap_m;
  }
  placement_.arm_B = {0.0, -d, z_arm};
  placement_.pivot_B = {0.0, 0.0, z_pivot};
  placement_.radius_m = m.radius_m;
}

FrameScene RigDrawing::scene_at(double theta_rad) const {
  const SimTK::State s = sim::state_at(model_, theta_rad);
  FrameScene scene = walk_decorations(sim::simbody_system(model_), s);
  add_board_chips(model_, s, scene);
  if (camera_.markers.enabled) {
    const Pose X_GB = to_pose(sim::simbody_arm(model_).getBodyTransform(s));
    scene.items.push_back(
        marker_disc(X_GB, placement_.arm_B, placement_.radius_m, camera_.markers.arm_color_rgb));
    scene.items.push_back(marker_disc(X_GB, placement_.pivot_B, placement_.radius_m,
                                      camera_.markers.pivot_color_rgb));
  }
  return scene;
}

MarkerPositions RigDrawing::markers_at(double theta_rad) const {
  const SimTK::State s = sim::state_at(model_, theta_rad);
  const Pose X_GB = to_pose(sim::simbody_arm(model_).getBodyTransform(s));
  return {X_GB.apply(placement_.arm_B), X_GB.apply(placement_.pivot_B)};
}

}  // namespace gyrorig::renders
