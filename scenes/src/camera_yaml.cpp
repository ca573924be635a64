// The `camera:` section: the virtual camera's pose and optics, its light, the caption and
// the fiducial markers. Keys, units, defaults and ranges: scenes/README.md, "camera".
#include <cmath>

#include "sections.hpp"

namespace gyrorig::scene {

namespace {

std::array<double, 3> triple(YamlReader& r, const std::string& key,
                             const std::array<double, 3>& def, Range range = {}) {
  const auto v = r.numbers(key, {def[0], def[1], def[2]}, range);
  return {v[0], v[1], v[2]};
}

double norm(const std::array<double, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// The optical tracker segments markers by hue: a colour minus its grey level.
std::array<double, 3> chroma(const std::array<double, 3>& c) {
  const double m = (c[0] + c[1] + c[2]) / 3.0;
  return {c[0] - m, c[1] - m, c[2] - m};
}

double hue_strength(const std::array<double, 3>& c) { return norm(chroma(c)); }

}  // namespace

renders::CameraSpec read_camera(YamlReader& r) {
  renders::CameraSpec c;
  const Range unit = Range::between(0.0, 1.0);
  c.eye_m = triple(r, "eye_m", c.eye_m);
  c.target_m = triple(r, "target_m", c.target_m);
  c.up = triple(r, "up", c.up);
  const std::array<double, 3> view{c.target_m[0] - c.eye_m[0], c.target_m[1] - c.eye_m[1],
                                   c.target_m[2] - c.eye_m[2]};
  // 1 mm: closer than that the viewing direction is not defined by anything real.
  if (norm(view) < 1e-3) r.fail("target_m", "must be at least 1 mm from eye_m");
  const std::array<double, 3> side{view[1] * c.up[2] - view[2] * c.up[1],
                                   view[2] * c.up[0] - view[0] * c.up[2],
                                   view[0] * c.up[1] - view[1] * c.up[0]};
  // The up vector must be at least ~0.5 deg away from the viewing direction.
  if (!(norm(side) > 0.01 * norm(view) * norm(c.up))) {
    r.fail("up", "must not be zero or along the viewing direction (eye_m to target_m)");
  }
  c.fov_y_deg = r.number("fov_y_deg", c.fov_y_deg, Range::between(1.0, 150.0));
  c.width_px = static_cast<int>(r.integer("width_px", c.width_px, 16, 8192));
  c.height_px = static_cast<int>(r.integer("height_px", c.height_px, 16, 8192));
  c.supersample = static_cast<int>(r.integer("supersample", c.supersample, 1, 4));
  // OSMesa's largest viewport is 16384 pixels a side (Mesa's MAX_VIEWPORT_WIDTH).
  if (c.width_px * c.supersample > 16384 || c.height_px * c.supersample > 16384) {
    r.fail("supersample",
           "width_px or height_px times supersample exceeds 16384, "
           "OSMesa's largest frame");
  }
  c.background_rgb = triple(r, "background_rgb", c.background_rgb, unit);
  c.overlay = r.boolean("overlay", c.overlay);
  {
    YamlReader l = r.child("light");
    c.light.direction = triple(l, "direction", c.light.direction);
    if (!(norm(c.light.direction) > 1e-9)) l.fail("direction", "must not be zero");
    c.light.color_rgb = triple(l, "color_rgb", c.light.color_rgb, unit);
    c.light.ambient = l.number("ambient", c.light.ambient, unit);
    c.light.specular = l.number("specular", c.light.specular, unit);
    l.finish();
  }
  {
    YamlReader m = r.child("markers");
    renders::MarkerSpec& s = c.markers;
    s.enabled = m.boolean("enabled", s.enabled);
    s.radius_m = m.number("radius_m", s.radius_m, {0.0, 0.05, true});
    s.arm_distance_m = m.number("arm_distance_m", s.arm_distance_m, Range::positive());
    s.arm_offset_z_m = m.optional_number("arm_offset_z_m", Range::between(-1.0, 1.0));
    s.arm_color_rgb = triple(m, "arm_color_rgb", s.arm_color_rgb, unit);
    s.pivot_offset_z_m = m.optional_number("pivot_offset_z_m", Range::between(-1.0, 1.0));
    s.pivot_color_rgb = triple(m, "pivot_color_rgb", s.pivot_color_rgb, unit);
    // 0.2: well clear of grey and of anti-aliased greys, so segmentation is unambiguous.
    if (hue_strength(s.arm_color_rgb) < 0.2) {
      m.fail("arm_color_rgb", "needs a strong hue (the tracker finds markers by colour)");
    }
    if (hue_strength(s.pivot_color_rgb) < 0.2) {
      m.fail("pivot_color_rgb", "needs a strong hue (the tracker finds markers by colour)");
    }
    // Hues at least 60 deg apart: then a pixel of one is never a core pixel of the other.
    const auto a = chroma(s.arm_color_rgb), b = chroma(s.pivot_color_rgb);
    if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] > 0.5 * norm(a) * norm(b) + 1e-12) {
      m.fail("pivot_color_rgb", "must differ in hue from arm_color_rgb by at least 60 degrees");
    }
    m.finish();
  }
  r.finish();
  return c;
}

}  // namespace gyrorig::scene
