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

HueSplit hue_split(const Eigen::Vector3d& color_rgb) {
  HueSplit h;
  h.chroma = chroma(color_rgb);
  // A grey marker has no hue to find it by; 0.05 of full scale is far below any usable one.
  if (h.chroma.norm() < 0.05) {
    throw std::invalid_argument("optical tracker: a marker colour must have a hue, not be grey");
  }
  h.unit_chroma = h.chroma / h.chroma.squaredNorm();
  return h;
}

// Every pixel's coverage, and whether it is core: so clearly the marker that the blob search
// may start from it and pass through it.
struct CoverageMap {
  int W = 0, H = 0;
  std::vector<double> coverage;
  std::vector<std::uint8_t> core;

  std::size_t idx(int x, int y) const { return static_cast<std::size_t>(y) * W + x; }
};

CoverageMap coverage_map(const OpticalImage& image, const HueSplit& h,
                         const OpticalTrackerParams& params) {
  CoverageMap m;
  m.W = image.width_px;
  m.H = image.height_px;
  m.coverage.resize(static_cast<std::size_t>(m.W) * m.H);
  m.core.assign(m.coverage.size(), 0);
  for (int y = 0; y < m.H; ++y) {
    for (int x = 0; x < m.W; ++x) {
      double a = 0.0, r = 0.0;
      split(image.rgb + 3 * m.idx(x, y), h, a, r);
      m.coverage[m.idx(x, y)] = a;
      m.core[m.idx(x, y)] = a >= params.min_core_coverage && r <= params.max_core_residual;
    }
  }
  return m;
}

struct Blobs {
  std::vector<int> label;  // per pixel: its blob, 1 up, or 0 if not core
  int best_label = 0;
  int best_size = 0;
};

// Largest 4-connected blob of core pixels; ties go to the first in scan order, so the same
// image always gives the same blob.
Blobs largest_blob(const CoverageMap& m) {
  Blobs b;
  b.label.assign(m.coverage.size(), 0);
  std::vector<std::size_t> stack;
  int next = 0;
  for (std::size_t start = 0; start < m.core.size(); ++start) {
    if (!m.core[start] || b.label[start] != 0) continue;
    ++next;
    int size = 0;
    stack.assign(1, start);
    b.label[start] = next;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++size;
      const int x = static_cast<int>(i % m.W), y = static_cast<int>(i / m.W);
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= m.W || ny[k] >= m.H) continue;
        const std::size_t j = m.idx(nx[k], ny[k]);
        if (m.core[j] && b.label[j] == 0) {
          b.label[j] = next;
          stack.push_back(j);
        }
      }
    }
    if (size > b.best_size) {
      b.best_size = size;
      b.best_label = next;
    }
  }
  return b;
}

// Chebyshev distance to the best blob, capped at g + 1, over the blob's bounding box grown by
// g: only that window can hold the marker's rim and surroundings, so the rest of the image is
// never visited.
struct DistanceWindow {
  int g = 0;
  int bx0 = 0, bx1 = -1, by0 = 0, by1 = -1, bw = 0;
  std::vector<int> dist;

  int at(int x, int y) const { return dist[static_cast<std::size_t>(y - by0) * bw + (x - bx0)]; }
};

DistanceWindow distance_window(const CoverageMap& m, const Blobs& b, int g) {
  int x0 = m.W, y0 = m.H, x1 = -1, y1 = -1;
  for (int y = 0; y < m.H; ++y) {
    for (int x = 0; x < m.W; ++x) {
      if (b.label[m.idx(x, y)] != b.best_label) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  DistanceWindow d;
  d.g = g;
  d.bx0 = std::max(0, x0 - g), d.bx1 = std::min(m.W - 1, x1 + g);
  d.by0 = std::max(0, y0 - g), d.by1 = std::min(m.H - 1, y1 + g);
  d.bw = d.bx1 - d.bx0 + 1;
  d.dist.assign(static_cast<std::size_t>(d.bw) * (d.by1 - d.by0 + 1), g + 1);
  for (int y = d.by0; y <= d.by1; ++y) {
    for (int x = d.bx0; x <= d.bx1; ++x) {
      if (b.label[m.idx(x, y)] != b.best_label) continue;
      for (int v = std::max(d.by0, y - g); v <= std::min(d.by1, y + g); ++v) {
        for (int u = std::max(d.bx0, x - g); u <= std::min(d.bx1, x + g); ++u) {
          int& dd = d.dist[static_cast<std::size_t>(v - d.by0) * d.bw + (u - d.bx0)];
          dd = std::min(dd, std::max(std::abs(u - x), std::abs(v - y)));
        }
      }
    }
  }
  return d;
}

// A tinted background gives every pixel a small coverage of its own (a bluish grey reads
// as about 1 % cyan); its median over the surroundings (distance e + 1 to g) is taken off
// every weight, so the rim adds the marker's area and nothing of the background's.
double background_coverage(const CoverageMap& m, const DistanceWindow& d, int e) {
  std::vector<double> around;
  for (int y = d.by0; y <= d.by1; ++y) {
    for (int x = d.bx0; x <= d.bx1; ++x) {
      if (d.at(x, y) > e && d.at(x, y) <= d.g) around.push_back(m.coverage[m.idx(x, y)]);
    }
  }
  double floor_cov = 0.0;
  if (!around.empty()) {
    std::nth_element(around.begin(), around.begin() + around.size() / 2, around.end());
    floor_cov = std::clamp(around[around.size() / 2], 0.0, 0.5);
  }
  return floor_cov;
}

// Each pixel within e of the blob weighs by its coverage above the background, so the
// centroid is that of the marker's area, not of a thresholded pixel set.
void add_weighted_centroid(const CoverageMap& m, const DistanceWindow& d, int e, double floor_cov,
                           MarkerBlob& blob) {
  double sw = 0.0, sx = 0.0, sy = 0.0;
  for (int y = d.by0; y <= d.by1; ++y) {
    for (int x = d.bx0; x <= d.bx1; ++x) {
      if (d.at(x, y) > e) continue;
      const double w =
          std::clamp((m.coverage[m.idx(x, y)] - floor_cov) / (1.0 - floor_cov), 0.0, 1.0);
      sw += w;
      sx += w * x;
      sy += w * y;
    }
  }
  blob.found = sw > 0.0;
  blob.coverage_sum = sw;
  if (blob.found) blob.centroid_px = {sx / sw, sy / sw};
}

}  // namespace

MarkerBlob find_marker(const OpticalImage& image, const Eigen::Vector3d& color_rgb,
                       const OpticalTrackerParams& params) {
  if (image.width_px <= 0 || image.height_px <= 0 || image.rgb == nullptr) {
    throw std::invalid_argument("optical tracker: empty image");
  }
  const HueSplit h = hue_split(color_rgb);
  const CoverageMap m = coverage_map(image, h, params);
  const Blobs b = largest_blob(m);
  MarkerBlob blob;
  blob.core_pixels = b.best_size;
  if (b.best_size < params.min_core_pixels) return blob;

  // The blob grown by edge_px (square neighbourhood) holds its anti-aliased rim; the two
  // pixels beyond are its surroundings, which give the background's own coverage.
  const int e = std::max(0, params.edge_px);
  const DistanceWindow d = distance_window(m, b, e + 2);
  add_weighted_centroid(m, d, e, background_coverage(m, d, e), blob);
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
