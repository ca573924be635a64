#include "gyrorig/renders/pinhole.hpp"

#include <cmath>
#include <stdexcept>
#include "gyrorig/core/units.hpp"

namespace gyrorig::renders {

namespace {
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
Vec3 unit(const Vec3& a) {
  const double n = norm(a);
  return {a[0] / n, a[1] / n, a[2] / n};
}
}  // namespace

PinholeCamera pinhole_camera(const CameraSpec& camera) {
  const Vec3 view = sub(camera.target_m, camera.eye_m);
  if (norm(view) < 1e-9) throw std::invalid_argument("camera: eye and target coincide");
  const Vec3 z = unit(view);
  const Vec3 side = cross(z, camera.up);
  // 1e-6 of a unit vector: the up vector must not be (numerically) along the view.
  if (norm(side) < 1e-6 * norm(camera.up) || norm(camera.up) < 1e-12) {
    throw std::invalid_argument("camera: up is along the viewing direction");
  }
  const Vec3 x = unit(side);
  const Vec3 y = cross(z, x);  // down in the image
  PinholeCamera c;
  c.width_px = camera.width_px;
  c.height_px = camera.height_px;
  const double half_fov = 0.5 * camera.fov_y_deg * core::kPi / 180.0;
  c.fy_px = 0.5 * camera.height_px / std::tan(half_fov);
  c.fx_px = c.fy_px;
  c.cx_px = 0.5 * camera.width_px - 0.5;
  c.cy_px = 0.5 * camera.height_px - 0.5;
  c.X_GC.R = {x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]};
  c.X_GC.p = camera.eye_m;
  return c;
}

std::array<double, 2> PinholeCamera::project(const Vec3& p_G) const {
  const Vec3 d = sub(p_G, X_GC.p);
  // p_C = R^T (p_G - eye)
  const double xc = X_GC.R[0] * d[0] + X_GC.R[3] * d[1] + X_GC.R[6] * d[2];
  const double yc = X_GC.R[1] * d[0] + X_GC.R[4] * d[1] + X_GC.R[7] * d[2];
  const double zc = X_GC.R[2] * d[0] + X_GC.R[5] * d[1] + X_GC.R[8] * d[2];
  if (!(zc > 0.0)) throw std::domain_error("camera: the point is not in front of the camera");
  return {fx_px * xc / zc + cx_px, fy_px * yc / zc + cy_px};
}

}  // namespace gyrorig::renders
