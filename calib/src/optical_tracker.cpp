#include "gyrorig/calib/optical_tracker.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {

namespace {

using core::kPi;

Eigen::Vector3d chroma(const Eigen::Vector3d& c) { return c - Eigen::Vector3d::Constant(c.mean()); }

struct HueSplit {
  Eigen::Vector3d unit_chroma;  // marker chroma / |marker chroma|^2, so a dot gives coverage
  Eigen::Vector3d chroma;
};

// Coverage of the marker colour in a pixel and the off-hue residual (both in units of the
// marker's chroma; see OpticalTrackerParams).
void split(const std::uint8_t* px, const HueSplit& h, double& coverage, double& residual) {
  const Eigen::Vector3d c(px[0] / 255.0, px[1] / 255.0, px[2] / 255.0);
  const Eigen::Vector3d cp = chroma(c);
  coverage = cp.dot(h.unit_chroma);
  residual = (cp - coverage * h.chroma).norm() / h.chroma.norm();
}

}  // namespace

MarkerBlob find_marker(const OpticalImage& image, const Eigen::Vector3d& color_rgb,
                       const OpticalTrackerParams& params) {
  if (image.width_px <= 0 || image.height_px <= 0 || image.rgb == nullptr) {
    throw std::invalid_argument("optical tracker: empty image");
  }
  HueSplit h;
  h.chroma = chroma(color_rgb);
  // A grey marker has no hue to find it by; 0.05 of full scale is far below any usable one.
  if (h.chroma.norm() < 0.05) {
    throw std::invalid_argument("optical tracker: a marker colour must have a hue, not be grey");
  }
  h.unit_chroma = h.chroma / h.chroma.squaredNorm();

  const int W = image.width_px, H = image.height_px;
  const auto idx = [W](int x, int y) { return static_cast<std::size_t>(y) * W + x; };
  std::vector<double> coverage(static_cast<std::size_t>(W) * H);
  std::vector<std::uint8_t> core(coverage.size(), 0);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      double a = 0.0, r = 0.0;
      split(image.rgb + 3 * idx(x, y), h, a, r);
      coverage[idx(x, y)] = a;
      core[idx(x, y)] = a >= params.min_core_coverage && r <= params.max_core_residual;
    }
  }

  // Largest 4-connected blob of core pixels; ties go to the first in scan order.
  std::vector<int> label(coverage.size(), 0);
  std::vector<std::size_t> stack;
  int best_label = 0, best_size = 0, next = 0;
  for (std::size_t start = 0; start < core.size(); ++start) {
    if (!core[start] || label[start] != 0) continue;
    ++next;
    int size = 0;
    stack.assign(1, start);
    label[start] = next;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++size;
      const int x = static_cast<int>(i % W), y = static_cast<int>(i / W);
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= W || ny[k] >= H) continue;
        const std::size_t j = idx(nx[k], ny[k]);
        if (core[j] && label[j] == 0) {
          label[j] = next;
          stack.push_back(j);
        }
      }
    }
    if (size > best_size) {
      best_size = size;
      best_label = next;
    }
  }
  MarkerBlob blob;
  blob.core_pixels = best_size;
  if (best_size < params.min_core_pixels) return blob;

  // The blob grown by edge_px (square neighbourhood) holds its anti-aliased rim; each pixel
  // there weighs by its coverage, so the centroid is that of the marker's area, not of a
  // thresholded pixel set.
  int x0 = W, y0 = H, x1 = -1, y1 = -1;
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      if (label[idx(x, y)] != best_label) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  const int e = std::max(0, params.edge_px);
  // Chebyshev distance to the blob, up to e + 2: the blob grown by e holds the marker and its
  // rim; the two pixels beyond are its surroundings.
  const int g = e + 2;
  const int bx0 = std::max(0, x0 - g), bx1 = std::min(W - 1, x1 + g);
  const int by0 = std::max(0, y0 - g), by1 = std::min(H - 1, y1 + g);
  const int bw = bx1 - bx0 + 1;
  std::vector<int> dist(static_cast<std::size_t>(bw) * (by1 - by0 + 1), g + 1);
  for (int y = by0; y <= by1; ++y) {
    for (int x = bx0; x <= bx1; ++x) {
      if (label[idx(x, y)] != best_label) continue;
      for (int v = std::max(by0, y - g); v <= std::min(by1, y + g); ++v) {
        for (int u = std::max(bx0, x - g); u <= std::min(bx1, x + g); ++u) {
          int& d = dist[static_cast<std::size_t>(v - by0) * bw + (u - bx0)];
          d = std::min(d, std::max(std::abs(u - x), std::abs(v - y)));
        }
      }
    }
  }
  // A tinted background gives every pixel a small coverage of its own (a bluish grey reads
  // as about 1 % cyan); its median over the surroundings is taken off every weight, so the
  // rim adds the marker's area and nothing of the background's.
  std::vector<double> around;
  for (int y = by0; y <= by1; ++y) {
    for (int x = bx0; x <= bx1; ++x) {
      if (dist[static_cast<std::size_t>(y - by0) * bw + (x - bx0)] > e &&
          dist[static_cast<std::size_t>(y - by0) * bw + (x - bx0)] <= g) {
        around.push_back(coverage[idx(x, y)]);
      }
    }
  }
  double floor_cov = 0.0;
  if (!around.empty()) {
    std::nth_element(around.begin(), around.begin() + around.size() / 2, around.end());
    floor_cov = std::clamp(around[around.size() / 2], 0.0, 0.5);
  }
  double sw = 0.0, sx = 0.0, sy = 0.0;
  for (int y = by0; y <= by1; ++y) {
    for (int x = bx0; x <= bx1; ++x) {
      if (dist[static_cast<std::size_t>(y - by0) * bw + (x - bx0)] > e) continue;
      const double w = std::clamp((coverage[idx(x, y)] - floor_cov) / (1.0 - floor_cov), 0.0, 1.0);
      sw += w;
      sx += w * x;
      sy += w * y;
    }
  }
  blob.found = sw > 0.0;
  blob.coverage_sum = sw;
  if (blob.found) blob.centroid_px = {sx / sw, sy / sw};
  return blob;
}

Eigen::Vector3d back_project(const OpticalCamera& camera, const Eigen::Vector2d& px,
                             const Eigen::Vector3d& plane_normal, double plane_offset_m) {
  const Eigen::Vector3d ray_C((px.x() - camera.cx_px) / camera.fx_px,
                              (px.y() - camera.cy_px) / camera.fy_px, 1.0);
  const Eigen::Vector3d ray_G = camera.R_GC * ray_C;
  const double denom = plane_normal.dot(ray_G);
  // 1e-9: a ray grazing the plane closer than that gives no usable intersection.
  if (std::abs(denom) < 1e-9 * plane_normal.norm() * ray_G.norm()) {
    throw std::domain_error("optical tracker: the viewing ray is parallel to the marker plane");
  }
  const double s = (plane_offset_m - plane_normal.dot(camera.p_GC)) / denom;
  if (!(s > 0.0)) {
    throw std::domain_error("optical tracker: the marker plane is behind the camera");
  }
  return camera.p_GC + s * ray_G;
}

Eigen::Vector2d project(const OpticalCamera& camera, const Eigen::Vector3d& p_G) {
  const Eigen::Vector3d p_C = camera.R_GC.transpose() * (p_G - camera.p_GC);
  if (!(p_C.z() > 0.0)) throw std::domain_error("optical tracker: point behind the camera");
  return {camera.fx_px * p_C.x() / p_C.z() + camera.cx_px,
          camera.fy_px * p_C.y() / p_C.z() + camera.cy_px};
}

double projected_disc_area_px(const OpticalCamera& camera, const Eigen::Vector3d& p_G,
                              const Eigen::Vector3d& normal, double radius_m) {
  const Eigen::Vector3d to_eye = camera.p_GC - p_G;
  const double depth = camera.R_GC.col(2).dot(-to_eye);
  if (!(depth > 0.0)) throw std::domain_error("optical tracker: point behind the camera");
  return kPi * radius_m * radius_m * camera.fx_px * camera.fy_px *
         std::abs(normal.normalized().dot(to_eye)) / (depth * depth * depth);
}

OpticalFix track_pendulum(const OpticalImage& image, const OpticalTrackerParams& params) {
  const double n_norm = params.plane_normal.norm();
  if (!(n_norm > 0.0)) throw std::invalid_argument("optical tracker: zero plane normal");
  const Eigen::Vector3d n = params.plane_normal / n_norm;
  Eigen::Vector3d u = params.zero_direction - params.zero_direction.dot(n) * n;
  // The zero direction must have a part in the plane: 1e-6 of a unit vector at least.
  if (u.norm() < 1e-6 * std::max(1.0, params.zero_direction.norm())) {
    throw std::invalid_argument("optical tracker: the zero direction is along the plane normal");
  }
  u.normalize();
  const Eigen::Vector3d v = n.cross(u);  // theta = +90 deg: counter-clockwise seen from +n

  OpticalFix fix;
  fix.arm = find_marker(image, params.arm.color_rgb, params);
  fix.pivot = find_marker(image, params.pivot.color_rgb, params);
  if (!fix.arm.found || !fix.pivot.found) {
    fix.problem = !fix.arm.found && !fix.pivot.found ? "neither marker is in view"
                  : !fix.arm.found                   ? "the arm marker is not in view"
                                                     : "the pivot marker is not in view";
    return fix;
  }
  fix.arm_G = back_project(params.camera, fix.arm.centroid_px, n, params.arm.plane_offset_m);
  fix.pivot_G = back_project(params.camera, fix.pivot.centroid_px, n, params.pivot.plane_offset_m);
  for (auto [blob, marker, p, name] :
       {std::tuple{&fix.arm, &params.arm, fix.arm_G, "arm"},
        std::tuple{&fix.pivot, &params.pivot, fix.pivot_G, "pivot"}}) {
    if (!(marker->radius_m > 0.0)) continue;
    blob->expected_area_px = projected_disc_area_px(params.camera, p, n, marker->radius_m);
    const double ratio = blob->coverage_sum / blob->expected_area_px;
    if (ratio < params.min_area_fraction || ratio > params.max_area_fraction) {
      fix.problem = std::string("the ") + name + " marker covers " +
                    std::to_string(static_cast<int>(std::lround(100.0 * ratio))) +
                    " % of its expected area: " +
                    (ratio < 1.0 ? "partly hidden" : "merged with something of its colour");
      return fix;
    }
  }
  const Eigen::Vector3d r = fix.arm_G - fix.pivot_G;
  fix.theta_rad = std::atan2(r.dot(v), r.dot(u));
  fix.found = true;
  return fix;
}

}  // namespace gyrorig::calib
