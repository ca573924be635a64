#include "gyrorig/renders/overlay.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gyrorig::renders {

namespace {

// Rows top to bottom, bit 4 the leftmost column.
struct Glyph {
  char c;
  std::array<std::uint8_t, 7> rows;
};

constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
    {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
    {'a', {0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F}},
    {'d', {0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}},
    {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {'g', {0x00, 0x0F, 0x11, 0x11, 0x0F, 0x01, 0x0E}},
    {'h', {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x11}},
    {'s', {0x00, 0x00, 0x0E, 0x10, 0x0E, 0x01, 0x1E}},
    {'t', {0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06}},
};

const Glyph& glyph(char c) {
  for (const auto& g : kFont) {
    if (g.c == c) return g;
  }
  throw std::invalid_argument(std::string("renders: the overlay font has no glyph for '") + c +
                              "'");
}

void fill_rect(RgbImage& image, int x0, int y0, int w, int h, std::array<std::uint8_t, 3> c,
               int alpha_256) {
  const int x1 = std::min(image.width, x0 + w), y1 = std::min(image.height, y0 + h);
  for (int y = std::max(0, y0); y < y1; ++y) {
    for (int x = std::max(0, x0); x < x1; ++x) {
      std::uint8_t* p = image.at(x, y);
      for (int k = 0; k < 3; ++k) {
        p[k] = static_cast<std::uint8_t>((p[k] * (256 - alpha_256) + c[k] * alpha_256) >> 8);
      }
    }
  }
}

}  // namespace

int text_width_px(std::string_view text, int scale) {
  if (text.empty()) return 0;
  return static_cast<int>(text.size()) * 6 * scale - scale;
}

void draw_text(RgbImage& image, int x, int y, std::string_view text, int scale,
               std::array<std::uint8_t, 3> color) {
  if (scale < 1) throw std::invalid_argument("renders: text scale must be at least 1");
  for (std::size_t i = 0; i < text.size(); ++i) {
    const Glyph& g = glyph(text[i]);
    const int gx = x + static_cast<int>(i) * 6 * scale;
    for (int r = 0; r < 7; ++r) {
      for (int col = 0; col < 5; ++col) {
        if ((g.rows[static_cast<std::size_t>(r)] >> (4 - col)) & 1) {
          fill_rect(image, gx + col * scale, y + r * scale, scale, scale, color, 256);
        }
      }
    }
  }
}

void draw_time_angle(RgbImage& image, double t_s, double theta_deg) {
  char line1[48], line2[48];
  std::snprintf(line1, sizeof line1, "t = %.3f s", t_s);
  std::snprintf(line2, sizeof line2, "theta = %+.2f deg", theta_deg);
  const int scale = image.height >= 360 ? 2 : 1;
  const int pad = 3 * scale, gap = 3 * scale;
  const int w = std::max(text_width_px(line1, scale), text_width_px(line2, scale)) + 2 * pad;
  const int h = 2 * text_height_px(scale) + gap + 2 * pad;
  fill_rect(image, 4, 4, w, h, {255, 255, 255}, 200);
  draw_text(image, 4 + pad, 4 + pad, line1, scale, {20, 20, 20});
  draw_text(image, 4 + pad, 4 + pad + text_height_px(scale) + gap, line2, scale, {20, 20, 20});
}

}  // namespace gyrorig::renders
