#include "gyrorig/renders_gl/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "gl_api.hpp"
#include "gl_context.hpp"
#include "gyrorig/core/units.hpp"
#include "gyrorig/renders/pinhole.hpp"

namespace gyrorig::renders {

namespace {

// Unit shapes are fine enough that their facets do not show at 640x480 for parts a few
// centimetres across; the cost is a few thousand vertices per frame.
constexpr int kSegments = 48;
constexpr int kStacks = 24;
constexpr double kNear_m = 0.01;  // depth resolution at 1.5 m: about 0.01 mm with 24 bits
constexpr double kFar_m = 100.0;

using Mat4 = std::array<double, 16>;  // column-major, as OpenGL takes it

Mat4 model_matrix(const Pose& X, const Vec3& s) {
  // [R * diag(s), p; 0, 1]
  Mat4 m{};
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) m[4 * c + r] = X.R[3 * r + c] * s[static_cast<std::size_t>(c)];
  }
  m[12] = X.p[0];
  m[13] = X.p[1];
  m[14] = X.p[2];
  m[15] = 1.0;
  return m;
}

void vertex(double x, double y, double z) { gl().Vertex3d(x, y, z); }

GLuint compile_cube() {
  const GLuint list = gl().GenLists(1);
  gl().NewList(list, GL_COMPILE);
  gl().Begin(GL_TRIANGLES);
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      double n[3] = {0, 0, 0};
      n[axis] = sign;
      gl().Normal3d(n[0], n[1], n[2]);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      double corner[4][3];
      const double uu[4] = {-1, 1, 1, -1}, vv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = sign;
        corner[k][u] = uu[k];
        corner[k][v] = vv[k];
      }
      for (int k : {0, 1, 2, 0, 2, 3}) vertex(corner[k][0], corner[k][1], corner[k][2]);
    }
  }
  gl().End();
  gl().EndList();
  return list;
}

// Radius 1, axis along y from -1 to 1, with caps.
GLuint compile_cylinder() {
  const GLuint list = gl().GenLists(1);
  gl().NewList(list, GL_COMPILE);
  gl().Begin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2.0 * core::kPi * i / kSegments;
    const double c = std::cos(a), s = std::sin(a);
    gl().Normal3d(c, 0, s);
    vertex(c, 1, s);
    vertex(c, -1, s);
  }
  gl().End();
  for (int sign = -1; sign <= 1; sign += 2) {
    gl().Begin(GL_TRIANGLE_FAN);
    gl().Normal3d(0, sign, 0);
    vertex(0, sign, 0);
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2.0 * core::kPi * i / kSegments;
      vertex(std::cos(a), sign, std::sin(a));
    }
    gl().End();
  }
  gl().EndList();
  return list;
}

GLuint compile_sphere() {
  const GLuint list = gl().GenLists(1);
  gl().NewList(list, GL_COMPILE);
  for (int j = 0; j < kStacks; ++j) {
    const double t0 = core::kPi * j / kStacks, t1 = core::kPi * (j + 1) / kStacks;
    gl().Begin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2.0 * core::kPi * i / kSegments;
      for (double t : {t0, t1}) {
        const double x = std::sin(t) * std::cos(a), y = std::cos(t), z = std::sin(t) * std::sin(a);
        gl().Normal3d(x, y, z);
        vertex(x, y, z);
      }
    }
    gl().End();
  }
  gl().EndList();
  return list;
}

// Base radius 1 in the x-z plane at y = 0, apex at y = 1.
GLuint compile_cone() {
  const GLuint list = gl().GenLists(1);
  gl().NewList(list, GL_COMPILE);
  gl().Begin(GL_TRIANGLES);
  for (int i = 0; i < kSegments; ++i) {
    const double a0 = 2.0 * core::kPi * i / kSegments, a1 = 2.0 * core::kPi * (i + 1) / kSegments;
    const double am = 0.5 * (a0 + a1);
    const double k = 1.0 / std::sqrt(2.0);  // side normal of a unit-height, unit-radius cone
    gl().Normal3d(k * std::cos(am), k, k * std::sin(am));
    vertex(0, 1, 0);
    gl().Normal3d(k * std::cos(a1), k, k * std::sin(a1));
    vertex(std::cos(a1), 0, std::sin(a1));
    gl().Normal3d(k * std::cos(a0), k, k * std::sin(a0));
    vertex(std::cos(a0), 0, std::sin(a0));
  }
  gl().End();
  gl().Begin(GL_TRIANGLE_FAN);
  gl().Normal3d(0, -1, 0);
  vertex(0, 0, 0);
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2.0 * core::kPi * i / kSegments;
    vertex(std::cos(a), 0, std::sin(a));
  }
  gl().End();
  gl().EndList();
  return list;
}

// Radius 1 in the x-y plane, facing +z.
GLuint compile_disc() {
  const GLuint list = gl().GenLists(1);
  gl().NewList(list, GL_COMPILE);
  gl().Begin(GL_TRIANGLE_FAN);
  gl().Normal3d(0, 0, 1);
  vertex(0, 0, 0);
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2.0 * core::kPi * i / kSegments;
    vertex(std::cos(a), std::sin(a), 0);
  }
  gl().End();
  gl().EndList();
  return list;
}

void draw_torus(double ring, double tube) {
  for (int j = 0; j < kStacks; ++j) {
    gl().Begin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2.0 * core::kPi * i / kSegments;
      for (int k : {j, j + 1}) {
        const double b = 2.0 * core::kPi * k / kStacks;
        const double nx = std::cos(b) * std::cos(a), ny = std::cos(b) * std::sin(a);
        const double nz = std::sin(b);
        gl().Normal3d(nx, ny, nz);
        vertex(ring * std::cos(a) + tube * nx, ring * std::sin(a) + tube * ny, tube * nz);
      }
    }
    gl().End();
  }
}

void draw_mesh(const TriangleMesh& mesh) {
  const auto n = static_cast<int>(mesh.vertices.size());
  gl().Begin(GL_TRIANGLES);
  for (const auto& t : mesh.triangles) {
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= n || t[1] >= n || t[2] >= n) {
      throw std::invalid_argument("renders: a mesh triangle names a vertex it does not have");
    }
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    gl().Normal3d(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
    for (const Vec3* p : {&a, &b, &c}) vertex((*p)[0], (*p)[1], (*p)[2]);
  }
  gl().End();
}

void line(const Vec3& a, const Vec3& b) {
  vertex(a[0], a[1], a[2]);
  vertex(b[0], b[1], b[2]);
}

}  // namespace

struct Renderer::Impl {
  CameraSpec camera;
  int S = 1;  // supersampling per axis
  GlContext context;
  GLuint cube = 0, cylinder = 0, sphere = 0, cone = 0, disc = 0;
  Mat4 projection{};
  Mat4 view{};
  Vec3 view_dir{0, 0, -1};  // for sorting translucent items far to near

  explicit Impl(const CameraSpec& c)
      : camera(c),
        S(c.supersample),
        context(c.width_px * c.supersample, c.height_px * c.supersample) {
    const PinholeCamera pin = pinhole_camera(c);
    // Projection matching the pinhole exactly: principal point at the image centre.
    projection = {};
    projection[0] = 2.0 * pin.fx_px / c.width_px;
    projection[5] = 2.0 * pin.fy_px / c.height_px;
    projection[10] = (kFar_m + kNear_m) / (kNear_m - kFar_m);
    projection[11] = -1.0;
    projection[14] = 2.0 * kFar_m * kNear_m / (kNear_m - kFar_m);
    // Eye coordinates: x right, y up, z backwards = diag(1, -1, -1) * C's axes.
    const auto& R = pin.X_GC.R;  // columns: x_C, y_C, z_C in G
    const double sign[3] = {1, -1, -1};
    view = {};
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) view[4 * col + r] = sign[r] * R[3 * col + r];
      const Vec3& e = pin.X_GC.p;
      view[12 + r] = -(view[r] * e[0] + view[4 + r] * e[1] + view[8 + r] * e[2]);
    }
    view[15] = 1.0;
    view_dir = {R[2], R[5], R[8]};

    const GlContext::Binding bound(context);
    cube = compile_cube();
    cylinder = compile_cylinder();
    sphere = compile_sphere();
    cone = compile_cone();
    disc = compile_disc();
    setup_state();
  }

  void setup_state() {
    gl().Enable(GL_DEPTH_TEST);
    gl().DepthFunc(GL_LESS);
    gl().Disable(GL_CULL_FACE);  // discs and open meshes are seen from both sides
    gl().Enable(
        GL_NORMALIZE);  // scaled shapes: normals through the inverse transpose, renormalised
    gl().ShadeModel(GL_SMOOTH);
    gl().Enable(GL_LIGHT0);
    gl().Enable(GL_COLOR_MATERIAL);
    gl().ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    const float zero[4] = {0, 0, 0, 1};
    gl().LightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    const LightSpec& L = camera.light;
    auto f = [](double v) { return static_cast<float>(v); };
    const float amb[4] = {f(L.ambient * L.color_rgb[0]), f(L.ambient * L.color_rgb[1]),
                          f(L.ambient * L.color_rgb[2]), 1};
    // Diffuse is what the ambient leaves, so a part facing the light shows its own colour.
    const double d = 1.0 - L.ambient;
    const float dif[4] = {f(d * L.color_rgb[0]), f(d * L.color_rgb[1]), f(d * L.color_rgb[2]), 1};
    const float spe[4] = {f(L.specular * L.color_rgb[0]), f(L.specular * L.color_rgb[1]),
                          f(L.specular * L.color_rgb[2]), 1};
    gl().Lightfv(GL_LIGHT0, GL_AMBIENT, amb);
    gl().Lightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    gl().Lightfv(GL_LIGHT0, GL_SPECULAR, spe);
    const float white[4] = {1, 1, 1, 1};
    gl().Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    gl().Materialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    gl().Enable(GL_BLEND);
    gl().BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl().Viewport(0, 0, context.width(), context.height());
    gl().MatrixMode(GL_PROJECTION);
    gl().LoadMatrixd(projection.data());
    gl().MatrixMode(GL_MODELVIEW);
  }

  void draw(const FrameItem& it) {
    const Mat4 M = model_matrix(it.X_GD, it.scale);
    gl().PushMatrix();
    gl().MultMatrixd(M.data());
    const bool lit = !it.unlit && it.kind != ShapeKind::kLine && it.kind != ShapeKind::kPoint &&
                     it.kind != ShapeKind::kFrame;
    if (lit) {
      gl().Enable(GL_LIGHTING);
      // Closed solids carry outward normals and only their outside is seen: light them as
      // given. Discs and meshes may be seen from behind: two-sided lighting flips the
      // normal of back faces (meshes get normals from their winding, so that is consistent).
      const bool open = it.kind == ShapeKind::kCircle || it.kind == ShapeKind::kMesh;
      gl().LightModeli(GL_LIGHT_MODEL_TWO_SIDE, open ? GL_TRUE : GL_FALSE);
    } else {
      gl().Disable(GL_LIGHTING);
    }
    gl().PolygonMode(GL_FRONT_AND_BACK, it.look == Look::kWireframe ? GL_LINE
                                        : it.look == Look::kPoints  ? GL_POINT
                                                                    : GL_FILL);
    gl().LineWidth(static_cast<float>(it.line_width_px * S));
    gl().PointSize(static_cast<float>(3 * S));
    gl().Color4d(it.color_rgb[0], it.color_rgb[1], it.color_rgb[2], it.opacity);
    auto scaled = [](const Vec3& d) { gl().Scaled(d[0], d[1], d[2]); };
    switch (it.kind) {
      case ShapeKind::kBrick:
        scaled(it.dims);
        gl().CallList(cube);
        break;
      case ShapeKind::kCylinder:
        scaled({it.dims[0], it.dims[1], it.dims[0]});
        gl().CallList(cylinder);
        break;
      case ShapeKind::kEllipsoid:
        scaled(it.dims);
        gl().CallList(sphere);
        break;
      case ShapeKind::kCircle:
        scaled({it.dims[0], it.dims[0], 1.0});
        gl().CallList(disc);
        break;
      case ShapeKind::kCone:
        scaled({it.dims[0], it.dims[1], it.dims[0]});
        gl().CallList(cone);
        break;
      case ShapeKind::kTorus:
        draw_torus(it.dims[0], it.dims[1]);
        break;
      case ShapeKind::kMesh:
        if (it.mesh) draw_mesh(*it.mesh);
        break;
      case ShapeKind::kLine:
        gl().Begin(GL_LINES);
        line(it.p1, it.p2);
        gl().End();
        break;
      case ShapeKind::kPoint:
        gl().Begin(GL_POINTS);
        vertex(it.p1[0], it.p1[1], it.p1[2]);
        gl().End();
        break;
      case ShapeKind::kFrame: {
        const double L = it.dims[0];
        gl().Begin(GL_LINES);
        for (int a = 0; a < 3; ++a) {
          Vec3 e{0, 0, 0};
          e[static_cast<std::size_t>(a)] = L;
          if (!it.color_given) gl().Color3d(a == 0, a == 1, a == 2);  // x red, y green, z blue
          line({0, 0, 0}, e);
        }
        gl().End();
        break;
      }
      case ShapeKind::kArrow:
        draw_arrow(it);
        break;
    }
    gl().PopMatrix();
  }

  void draw_arrow(const FrameItem& it) {
    const Vec3 d{it.p2[0] - it.p1[0], it.p2[1] - it.p1[1], it.p2[2] - it.p1[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (len <= 0) return;
    const double tip = std::min(it.dims[0] > 0 ? it.dims[0] : 0.2 * len, len);
    const Vec3 u{d[0] / len, d[1] / len, d[2] / len};
    const Vec3 base{it.p2[0] - tip * u[0], it.p2[1] - tip * u[1], it.p2[2] - tip * u[2]};
    gl().Disable(GL_LIGHTING);
    gl().Begin(GL_LINES);
    line(it.p1, base);
    gl().End();
    // Tip: the unit cone turned so its +y runs along u (rotation about y x u).
    gl().Enable(GL_LIGHTING);
    gl().PushMatrix();
    gl().Translated(base[0], base[1], base[2]);
    const double angle = std::acos(std::clamp(u[1], -1.0, 1.0)) * 180.0 / core::kPi;
    if (std::abs(u[0]) + std::abs(u[2]) > 1e-12) {
      gl().Rotated(angle, u[2], 0.0, -u[0]);
    } else if (u[1] < 0) {
      gl().Rotated(180.0, 1.0, 0.0, 0.0);
    }
    gl().Scaled(tip / 3.0, tip, tip / 3.0);
    gl().CallList(cone);
    gl().PopMatrix();
  }

  RgbImage render(const FrameScene& scene) {
    const GlContext::Binding bound(context);
    const auto& bg = camera.background_rgb;
    gl().ClearColor(static_cast<float>(bg[0]), static_cast<float>(bg[1]), static_cast<float>(bg[2]),
                    1.0f);
    gl().Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl().LoadMatrixd(view.data());
    const Vec3& dir = camera.light.direction;
    const float to_light[4] = {static_cast<float>(-dir[0]), static_cast<float>(-dir[1]),
                               static_cast<float>(-dir[2]), 0.0f};
    gl().Lightfv(GL_LIGHT0, GL_POSITION, to_light);  // in G: the view matrix is loaded

    // Opaque first, then translucent far to near.
    std::vector<std::size_t> translucent;
    gl().DepthMask(GL_TRUE);
    for (std::size_t i = 0; i < scene.items.size(); ++i) {
      if (scene.items[i].opacity < 1.0) {
        if (scene.items[i].opacity > 0.0) translucent.push_back(i);
        continue;
      }
      draw(scene.items[i]);
    }
    if (!translucent.empty()) {
      auto depth = [&](std::size_t i) {
        const Vec3& p = scene.items[i].X_GD.p;
        return p[0] * view_dir[0] + p[1] * view_dir[1] + p[2] * view_dir[2];
      };
      std::stable_sort(translucent.begin(), translucent.end(),
                       [&](std::size_t a, std::size_t b) { return depth(a) > depth(b); });
      // Each translucent item shows only its nearest surface, blended once: a depth-only
      // pass first, then colour where the depth is that surface's. Without it a solid's
      // back faces would blend in a second time.
      gl().DepthFunc(GL_LEQUAL);
      for (std::size_t i : translucent) {
        gl().ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        draw(scene.items[i]);
        gl().ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        gl().DepthMask(GL_FALSE);
        draw(scene.items[i]);
        gl().DepthMask(GL_TRUE);
      }
      gl().DepthFunc(GL_LESS);
    }
    gl().Finish();
    return resolve();
  }

  // Box-filters the S x S samples of each pixel and flips to top-row-first RGB.
  RgbImage resolve() const {
    const int W = camera.width_px, H = camera.height_px, HW = context.width();
    const std::uint8_t* src = context.pixels();
    RgbImage out(W, H);
    const int n = S * S;
    std::vector<int> sum(3 * static_cast<std::size_t>(W));
    for (int y = 0; y < H; ++y) {
      std::fill(sum.begin(), sum.end(), 0);
      for (int k = 0; k < S; ++k) {
        const int row = context.height() - 1 - (y * S + k);  // GL's rows run bottom-up
        const std::uint8_t* p = src + 4 * static_cast<std::size_t>(row) * HW;
        for (int x = 0; x < W; ++x) {
          for (int dx = 0; dx < S; ++dx, p += 4) {
            sum[3 * x] += p[0];
            sum[3 * x + 1] += p[1];
            sum[3 * x + 2] += p[2];
          }
        }
      }
      std::uint8_t* dst = out.at(0, y);
      for (int i = 0; i < 3 * W; ++i) dst[i] = static_cast<std::uint8_t>((sum[i] + n / 2) / n);
    }
    return out;
  }
};

void require_gl() { gl(); }

Renderer::Renderer(const CameraSpec& camera) {
  if (camera.width_px <= 0 || camera.height_px <= 0 || camera.supersample < 1) {
    throw std::invalid_argument("renders: camera size and supersampling must be positive");
  }
  impl_ = std::make_unique<Impl>(camera);
}

Renderer::~Renderer() = default;

RgbImage Renderer::render(const FrameScene& scene) { return impl_->render(scene); }

const CameraSpec& Renderer::camera() const { return impl_->camera; }

std::string Renderer::gl_version() const { return impl_->context.version(); }

}  // namespace gyrorig::renders
