// The Simbody walk on a throwaway two-body system carrying one decoration of every kind:
// every visible decoration comes out once, placed at X_GB * X_BD computed here from Simbody's
// own body transforms, with its scale, colour, opacity and representation.
#include "gyrorig/renders/decoration_walk.hpp"

#include <Simbody.h>
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <vector>

namespace {

using namespace SimTK;
using gyrorig::renders::FrameItem;
using gyrorig::renders::FrameScene;
using gyrorig::renders::Look;
using gyrorig::renders::ShapeKind;
using gyrorig::renders::walk_decorations;
using V3 = gyrorig::renders::Vec3;

void expect_pose(const gyrorig::renders::Pose& got, const Transform& want, const char* what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got.p[static_cast<std::size_t>(i)], want.p()[i], 1e-12) << what;
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(got.R[3 * i + j], want.R()[i][j], 1e-12) << what;
  }
}

// A square pyramid: one quad (fanned into two triangles) and four triangles.
PolygonalMesh pyramid() {
  PolygonalMesh m;
  for (const Vec3& v :
       {Vec3(-1, 0, -1), Vec3(1, 0, -1), Vec3(1, 0, 1), Vec3(-1, 0, 1), Vec3(0, 1, 0)}) {
    m.addVertex(0.01 * v);
  }
  m.addFace(Array_<int>{0, 1, 2, 3});
  for (int i = 0; i < 4; ++i) m.addFace(Array_<int>{i, (i + 1) % 4, 4});
  return m;
}

struct Throwaway {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  MobilizedBodyIndex arm, tip;
  Transform X_AD_cyl{Rotation(0.4, XAxis), Vec3(0.01, -0.2, 0.003)};
  Transform X_TD_mesh{Rotation(-0.3, ZAxis), Vec3(0.0, 0.02, 0.0)};

  Throwaway() {
    matter.setShowDefaultGeometry(false);
    matter.updGround().addBodyDecoration(
        Vec3(0, -0.7, 0), DecorativeBrick(Vec3(0.2, 0.01, 0.1)).setColor(Vec3(0.5, 0.3, 0.2)));
    matter.updGround().addBodyDecoration(
        Vec3(0), DecorativeSphere(0.1).setRepresentation(DecorativeGeometry::Hide));
    matter.updGround().addBodyDecoration(Vec3(0), DecorativeText("label"));

    Body::Rigid body(MassProperties(1.0, Vec3(0), UnitInertia(0.01)));
    body.addDecoration(X_AD_cyl, DecorativeCylinder(0.02, 0.1)
                                     .setScaleFactors(Vec3(2, -1, 0.5))
                                     .setOpacity(0.5)
                                     .setRepresentation(DecorativeGeometry::DrawWireframe));
    body.addDecoration(Vec3(0, -0.1, 0), DecorativeEllipsoid(Vec3(0.01, 0.02, 0.03)));
    body.addDecoration(Vec3(0),
                       DecorativeLine(Vec3(0, 0, 0), Vec3(0, -0.5, 0)).setLineThickness(3));
    body.addDecoration(Vec3(0), DecorativeFrame(0.05));
    MobilizedBody::Pin pin(matter.Ground(), Transform(), body, Transform());
    arm = pin.getMobilizedBodyIndex();

    Body::Rigid small(MassProperties(0.1, Vec3(0), UnitInertia(0.001)));
    small.addDecoration(Vec3(0), DecorativeCircle(0.01));
    small.addDecoration(Vec3(0), DecorativePoint(Vec3(0.001, 0.002, 0.003)));
    small.addDecoration(Vec3(0), DecorativeArrow(Vec3(0), Vec3(0, 0.1, 0), 0.02));
    small.addDecoration(Vec3(0), DecorativeCone(Vec3(0, 0, 0.01), UnitVec3(1, 0, 0), 0.05, 0.01));
    small.addDecoration(Vec3(0), DecorativeTorus(0.03, 0.005));
    small.addDecoration(X_TD_mesh, DecorativeMesh(pyramid()));
    // A composite: its members come out one by one, each with its own placement.
    Decorations both;
    both.addDecoration(Transform(Vec3(0.05, 0, 0)), DecorativeBrick(Vec3(0.001)));
    both.addDecoration(Transform(Vec3(-0.05, 0, 0)), DecorativeBrick(Vec3(0.002)));
    small.addDecoration(Vec3(0, 0, 0.1), both);
    MobilizedBody::Weld weld(pin, Transform(Rotation(0.2, YAxis), Vec3(0.0, -0.45, 0.01)), small,
                             Transform());
    tip = weld.getMobilizedBodyIndex();
    system.realizeTopology();
  }
};

// The throwaway system walked with the arm swung to 0.7 rad, so that a pose that forgot the
// body's own transform cannot pass.
struct Walked {
  Throwaway sys;
  State s = sys.system.getDefaultState();
  FrameScene scene;

  Walked() {
    sys.matter.getMobilizedBody(sys.arm).setOneQ(s, 0, 0.7);
    sys.system.realize(s, Stage::Position);
    scene = walk_decorations(sys.system, s);
  }
  const Transform& X_GA() const { return sys.matter.getMobilizedBody(sys.arm).getBodyTransform(s); }
  const Transform& X_GT() const { return sys.matter.getMobilizedBody(sys.tip).getBodyTransform(s); }
  std::vector<FrameItem> items(ShapeKind kind) const {
    std::vector<FrameItem> out;
    for (const FrameItem& it : scene.items) {
      if (it.kind == kind) out.push_back(it);
    }
    return out;
  }
};

TEST(DecorationWalk, EveryVisibleDecorationOnce) {
  const Walked w;
  EXPECT_EQ(w.scene.skipped_text, 1);
  std::map<ShapeKind, int> count;
  for (const FrameItem& it : w.scene.items) ++count[it.kind];
  EXPECT_EQ(count[ShapeKind::kBrick], 3);      // ground + two composite members
  EXPECT_EQ(count[ShapeKind::kEllipsoid], 1);  // the hidden sphere is left out
  for (ShapeKind k : {ShapeKind::kCylinder, ShapeKind::kLine, ShapeKind::kFrame, ShapeKind::kCircle,
                      ShapeKind::kPoint, ShapeKind::kArrow, ShapeKind::kCone, ShapeKind::kTorus,
                      ShapeKind::kMesh}) {
    EXPECT_EQ(count[k], 1) << static_cast<int>(k);
  }
}

TEST(DecorationWalk, BricksOnGroundAndCompositeMembersEachPlaced) {
  const Walked w;
  int composite = 0;
  for (const FrameItem& it : w.items(ShapeKind::kBrick)) {
    if (it.body == 0) {
      expect_pose(it.X_GD, Transform(Vec3(0, -0.7, 0)), "ground brick");
      EXPECT_TRUE(it.color_given);
      EXPECT_DOUBLE_EQ(it.color_rgb[0], 0.5);
      EXPECT_DOUBLE_EQ(it.dims[0], 0.2);
    } else {
      EXPECT_EQ(it.body, static_cast<int>(w.sys.tip));
      const double x = it.dims[0] == 0.001 ? 0.05 : -0.05;
      expect_pose(it.X_GD, w.X_GT() * Transform(Vec3(x, 0, 0.1)), "composite member");
      ++composite;
    }
  }
  EXPECT_EQ(composite, 2);
}

TEST(DecorationWalk, CylinderWithItsPoseAndLook) {
  const Walked w;
  ASSERT_EQ(w.items(ShapeKind::kCylinder).size(), 1u);  // else the loop below checks nothing
  for (const FrameItem& it : w.items(ShapeKind::kCylinder)) {
    EXPECT_EQ(it.body, static_cast<int>(w.sys.arm));
    expect_pose(it.X_GD, w.X_GA() * w.sys.X_AD_cyl, "cylinder");
    EXPECT_EQ(it.scale, (V3{2, 1, 0.5}));  // a factor <= 0 means the default, 1
    EXPECT_DOUBLE_EQ(it.opacity, 0.5);
    EXPECT_EQ(it.look, Look::kWireframe);
    EXPECT_FALSE(it.color_given);
    EXPECT_DOUBLE_EQ(it.dims[0], 0.02);
    EXPECT_DOUBLE_EQ(it.dims[1], 0.1);
  }
}

TEST(DecorationWalk, EllipsoidLineAndPointWithTheirGeometry) {
  const Walked w;
  ASSERT_EQ(w.items(ShapeKind::kEllipsoid).size(), 1u);  // else the loop below checks nothing
  for (const FrameItem& it : w.items(ShapeKind::kEllipsoid)) {
    expect_pose(it.X_GD, w.X_GA() * Transform(Vec3(0, -0.1, 0)), "ellipsoid");
    EXPECT_EQ(it.dims, (V3{0.01, 0.02, 0.03}));
  }
  ASSERT_EQ(w.items(ShapeKind::kLine).size(), 1u);  // else the loop below checks nothing
  for (const FrameItem& it : w.items(ShapeKind::kLine)) {
    EXPECT_DOUBLE_EQ(it.line_width_px, 3.0);
    EXPECT_EQ(it.p2, (V3{0, -0.5, 0}));
  }
  ASSERT_EQ(w.items(ShapeKind::kPoint).size(), 1u);  // else the loop below checks nothing
  for (const FrameItem& it : w.items(ShapeKind::kPoint)) {
    expect_pose(it.X_GD, w.X_GT(), "point");
    EXPECT_EQ(it.p1, (V3{0.001, 0.002, 0.003}));
  }
}

TEST(DecorationWalk, ConeFoldedIntoItsFrame) {
  const Walked w;
  ASSERT_EQ(w.items(ShapeKind::kCone).size(), 1u);  // else the loop below checks nothing
  for (const FrameItem& it : w.items(ShapeKind::kCone)) {
    // Folded into the frame: origin (0, 0, 0.01) of the tip body, +y along its +x.
    const Transform want =
        w.X_GT() * Transform(Rotation(UnitVec3(1, 0, 0), YAxis), Vec3(0, 0, 0.01));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(it.X_GD.p[static_cast<std::size_t>(i)], want.p()[i], 1e-12);
      EXPECT_NEAR(it.X_GD.R[3 * i + 1], want.R()[i][1], 1e-12);  // the cone's axis
    }
    EXPECT_DOUBLE_EQ(it.dims[0], 0.01);
    EXPECT_DOUBLE_EQ(it.dims[1], 0.05);
  }
}

TEST(DecorationWalk, MeshPlacedAndFannedIntoTriangles) {
  const Walked w;
  ASSERT_EQ(w.items(ShapeKind::kMesh).size(), 1u);  // else the loop below checks nothing
  for (const FrameItem& it : w.items(ShapeKind::kMesh)) {
    expect_pose(it.X_GD, w.X_GT() * w.sys.X_TD_mesh, "mesh");
    ASSERT_TRUE(it.mesh);
    ASSERT_EQ(it.mesh->vertices.size(), 5u);
    EXPECT_EQ(it.mesh->vertices[4], (V3{0, 0.01, 0}));
    ASSERT_EQ(it.mesh->triangles.size(), 6u);
    EXPECT_EQ(it.mesh->triangles[0], (std::array<int, 3>{0, 1, 2}));
    EXPECT_EQ(it.mesh->triangles[1], (std::array<int, 3>{0, 2, 3}));
    EXPECT_EQ(it.mesh->triangles[5], (std::array<int, 3>{3, 0, 4}));
  }
}

TEST(DecorationWalk, PosesFollowTheState) {
  Throwaway sys;
  for (double q : {-0.9, 0.0, 0.35}) {
    State s = sys.system.getDefaultState();
    sys.matter.getMobilizedBody(sys.arm).setOneQ(s, 0, q);
    sys.system.realize(s, Stage::Velocity);
    const FrameScene scene = walk_decorations(sys.system, s);
    int ellipsoids = 0;
    for (const FrameItem& it : scene.items) {
      if (it.kind != ShapeKind::kEllipsoid) continue;
      ++ellipsoids;
      // The ellipsoid sits 0.1 m down the arm: closed form for a pin about z.
      EXPECT_NEAR(it.X_GD.p[0], 0.1 * std::sin(q), 1e-12);
      EXPECT_NEAR(it.X_GD.p[1], -0.1 * std::cos(q), 1e-12);
    }
    EXPECT_EQ(ellipsoids, 1) << q;  // the one visible ellipsoid: the loop checked something
  }
}

TEST(DecorationWalk, NeedsPositions) {
  Throwaway sys;
  State s = sys.system.getDefaultState();
  sys.system.realize(s, Stage::Time);
  EXPECT_THROW(walk_decorations(sys.system, s), std::runtime_error);
}

}  // namespace
