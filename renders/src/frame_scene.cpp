#include "gyrorig/renders/frame_scene.hpp"

namespace gyrorig::renders {

Vec3 Pose::rotate(const Vec3& v) const {
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}

Vec3 Pose::apply(const Vec3& v) const {
  const Vec3 r = rotate(v);
  return {r[0] + p[0], r[1] + p[1], r[2] + p[2]};
}

Pose Pose::operator*(const Pose& other) const {
  Pose out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) s += R[3 * i + k] * other.R[3 * k + j];
      out.R[3 * i + j] = s;
    }
  }
  out.p = apply(other.p);
  return out;
}

}  // namespace gyrorig::renders
