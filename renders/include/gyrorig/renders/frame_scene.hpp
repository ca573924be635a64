#pragma once
// A frame as a plain list of shapes placed in the ground frame: what the Simbody walk
// produces and what the GL code draws (MuJoCo's mjvScene idea). No GL, no Simbody here, so
// the walk is testable without a context and the drawing without a model.
#include <array>
#include <memory>
#include <vector>

namespace gyrorig::renders {

using Vec3 = std::array<double, 3>;

// A rigid pose: rotation R (row-major 3x3) and translation p. X_GD maps points of a frame D
// into ground: p_G = R * p_D + p.
struct Pose {
  std::array<double, 9> R{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 p{0, 0, 0};

  Vec3 apply(const Vec3& v) const;   // R v + p
  Vec3 rotate(const Vec3& v) const;  // R v
  Pose operator*(const Pose& other) const;
};

// Triangles in the decoration's own frame (polygons are fanned into triangles).
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

enum class ShapeKind {
  kBrick,      // dims: half-lengths along D's x, y, z
  kCylinder,   // dims: radius, half-height (axis along D's y)
  kEllipsoid,  // dims: semi-axes along D's x, y, z (a sphere has three equal ones)
  kCircle,     // dims[0]: radius; a disc in D's x-y plane
  kCone,       // dims: base radius, height (base in D's x-z plane, apex at +y)
  kTorus,      // dims: ring radius, tube radius (ring in D's x-y plane)
  kLine,       // from p1 to p2 (in D)
  kPoint,      // at p1 (in D)
  kFrame,      // dims[0]: axis length; x, y, z axes of D as lines
  kArrow,      // from p1 to p2 (in D), dims[0]: tip length
  kMesh,       // mesh (in D)
};

enum class Look { kSurface, kWireframe, kPoints };

struct FrameItem {
  ShapeKind kind = ShapeKind::kBrick;
  int body = 0;         // Simbody MobilizedBodyIndex it hangs on; -1: added by renders
  Pose X_GD;            // the decoration frame in ground: X_GB * X_BD
  Vec3 scale{1, 1, 1};  // the decoration's scale factors, applied in D
  Vec3 dims{0, 0, 0};   // per kind, see ShapeKind
  Vec3 p1{0, 0, 0}, p2{0, 0, 0};
  Vec3 color_rgb{0.8, 0.8, 0.8};
  bool color_given = false;  // false: the decoration left its colour to the renderer
  double opacity = 1.0;
  double line_width_px = 1.0;
  Look look = Look::kSurface;
  bool unlit = false;  // drawn in its flat colour (fiducial markers)
  std::shared_ptr<const TriangleMesh> mesh;
};

struct FrameScene {
  std::vector<FrameItem> items;
  int skipped_text = 0;  // DecorativeText items: not drawn (no font for 3-D labels)
};

}  // namespace gyrorig::renders
