#include "gyrorig/renders/decoration_walk.hpp"

#include <Simbody.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace gyrorig::renders {

namespace {

using SimTK::DecorativeGeometry;

Vec3 to_vec3(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

Pose to_pose(const SimTK::Transform& X) {
  Pose out;
  const SimTK::Mat33& R = X.R().asMat33();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.R[3 * i + j] = R(i, j);
  }
  out.p = to_vec3(X.p());
  return out;
}

// A frame C at `origin` whose y axis is `axis` (unit); x and z chosen deterministically.
Pose frame_with_y_along(const Vec3& origin, const Vec3& axis) {
  const SimTK::Rotation R(SimTK::UnitVec3(axis[0], axis[1], axis[2]), SimTK::YAxis);
  Pose out = to_pose(SimTK::Transform(R, SimTK::Vec3(0)));
  out.p = origin;
  return out;
}

class Collector : public SimTK::DecorativeGeometryImplementation {
 public:
  Collector(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state, FrameScene& out)
      : matter_(matter), state_(state), out_(out) {}

  void implementPointGeometry(const SimTK::DecorativePoint& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kPoint, it)) return;
    it.p1 = to_vec3(g.getPoint());
    out_.items.push_back(std::move(it));
  }
  void implementLineGeometry(const SimTK::DecorativeLine& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kLine, it)) return;
    it.p1 = to_vec3(g.getPoint1());
    it.p2 = to_vec3(g.getPoint2());
    out_.items.push_back(std::move(it));
  }
  void implementBrickGeometry(const SimTK::DecorativeBrick& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kBrick, it)) return;
    it.dims = to_vec3(g.getHalfLengths());
    out_.items.push_back(std::move(it));
  }
  void implementCylinderGeometry(const SimTK::DecorativeCylinder& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kCylinder, it)) return;
    it.dims = {g.getRadius(), g.getHalfHeight(), 0.0};
    out_.items.push_back(std::move(it));
  }
  void implementCircleGeometry(const SimTK::DecorativeCircle& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kCircle, it)) return;
    it.dims = {g.getRadius(), 0.0, 0.0};
    out_.items.push_back(std::move(it));
  }
  void implementSphereGeometry(const SimTK::DecorativeSphere& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kEllipsoid, it)) return;
    it.dims = {g.getRadius(), g.getRadius(), g.getRadius()};
    out_.items.push_back(std::move(it));
  }
  void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kEllipsoid, it)) return;
    it.dims = to_vec3(g.getRadii());
    out_.items.push_back(std::move(it));
  }
  void implementFrameGeometry(const SimTK::DecorativeFrame& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kFrame, it)) return;
    it.dims = {g.getAxisLength(), 0.0, 0.0};
    out_.items.push_back(std::move(it));
  }
  void implementTextGeometry(const SimTK::DecorativeText&) override { ++out_.skipped_text; }
  void implementMeshGeometry(const SimTK::DecorativeMesh& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kMesh, it)) return;
    it.mesh = to_mesh(g.getMesh());
    out_.items.push_back(std::move(it));
  }
  void implementMeshFileGeometry(const SimTK::DecorativeMeshFile& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kMesh, it)) return;
    it.mesh = to_mesh(g.getMesh());  // loads the file on first use
    out_.items.push_back(std::move(it));
  }
  void implementTorusGeometry(const SimTK::DecorativeTorus& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kTorus, it)) return;
    it.dims = {g.getTorusRadius(), g.getTubeRadius(), 0.0};
    out_.items.push_back(std::move(it));
  }
  void implementArrowGeometry(const SimTK::DecorativeArrow& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kArrow, it)) return;
    it.p1 = to_vec3(g.getStartPoint());
    it.p2 = to_vec3(g.getEndPoint());
    it.dims = {g.getTipLength(), 0.0, 0.0};
    out_.items.push_back(std::move(it));
  }
  void implementConeGeometry(const SimTK::DecorativeCone& g) override {
    FrameItem it;
    if (!start(g, ShapeKind::kCone, it)) return;
    // The cone's own origin and direction become a frame C inside D, so the drawing code
    // sees one shape convention (base in x-z, apex along +y). Scale factors are applied in
    // D, so C must sit inside the scaled frame: fold only when the scale is uniform.
    const Vec3 s = it.scale;
    if (s[0] != s[1] || s[1] != s[2]) {
      throw std::runtime_error("renders: a DecorativeCone with non-uniform scale factors");
    }
    const Vec3 o = to_vec3(g.getOrigin());
    const Pose X_DC =
        frame_with_y_along({o[0] * s[0], o[1] * s[1], o[2] * s[2]}, to_vec3(g.getDirection()));
    it.X_GD = it.X_GD * X_DC;
    it.dims = {g.getBaseRadius() * s[0], g.getHeight() * s[0], 0.0};
    it.scale = {1, 1, 1};
    out_.items.push_back(std::move(it));
  }

 private:
  // Fills what every kind shares; false when the decoration is hidden.
  bool start(const DecorativeGeometry& g, ShapeKind kind, FrameItem& it) const {
    if (g.getRepresentation() == DecorativeGeometry::Hide) return false;
    const int body = g.getBodyId();
    if (body < 0 || body >= matter_.getNumBodies()) {
      throw std::runtime_error("renders: a decoration names body " + std::to_string(body) +
                               ", which the system does not have");
    }
    const SimTK::Transform& X_GB =
        matter_.getMobilizedBody(SimTK::MobilizedBodyIndex(body)).getBodyTransform(state_);
    it.kind = kind;
    it.body = body;
    it.X_GD = to_pose(X_GB * g.getTransform());
    const SimTK::Vec3& s = g.getScaleFactors();
    // Simbody: a factor <= 0 means "use the default", which is 1.
    for (int i = 0; i < 3; ++i) it.scale[static_cast<std::size_t>(i)] = s[i] > 0 ? s[i] : 1.0;
    const SimTK::Vec3& c = g.getColor();
    if (c[0] >= 0) {  // R < 0 means "default" for all three
      it.color_rgb = to_vec3(c);
      it.color_given = true;
    }
    it.opacity = g.getOpacity() >= 0 ? std::min(1.0, g.getOpacity()) : 1.0;
    it.line_width_px = g.getLineThickness() > 0 ? g.getLineThickness() : 1.0;
    switch (g.getRepresentation()) {
      case DecorativeGeometry::DrawPoints:
        it.look = Look::kPoints;
        break;
      case DecorativeGeometry::DrawWireframe:
        it.look = Look::kWireframe;
        break;
      default:
        it.look = Look::kSurface;
    }
    return true;
  }

  static std::shared_ptr<const TriangleMesh> to_mesh(const SimTK::PolygonalMesh& m) {
    auto out = std::make_shared<TriangleMesh>();
    out->vertices.reserve(static_cast<std::size_t>(m.getNumVertices()));
    for (int v = 0; v < m.getNumVertices(); ++v) {
      out->vertices.push_back(to_vec3(m.getVertexPosition(v)));
    }
    for (int f = 0; f < m.getNumFaces(); ++f) {
      const int n = m.getNumVerticesForFace(f);
      for (int k = 1; k + 1 < n; ++k) {  // fan: faces of Simbody meshes are convex polygons
        out->triangles.push_back(
            {m.getFaceVertex(f, 0), m.getFaceVertex(f, k), m.getFaceVertex(f, k + 1)});
      }
    }
    return out;
  }

  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::State& state_;
  FrameScene& out_;
};

}  // namespace

FrameScene walk_decorations(const SimTK::MultibodySystem& system, const SimTK::State& state) {
  if (state.getSystemStage() < SimTK::Stage::Position) {
    throw std::runtime_error("renders: the state must be realized to Position to be drawn");
  }
  SimTK::Array_<DecorativeGeometry> geometry;
  for (SimTK::Stage stage = SimTK::Stage::Topology; stage <= state.getSystemStage(); ++stage) {
    system.calcDecorativeGeometryAndAppend(state, stage, geometry);
  }
  FrameScene out;
  out.items.reserve(geometry.size());
  Collector collect(system.getMatterSubsystem(), state, out);
  for (const auto& g : geometry) g.implementGeometry(collect);
  return out;
}

}  // namespace gyrorig::renders
