#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "gyrorig/renders/image.hpp"

namespace gyrorig::renders {

// A tiny built-in 5x7 bitmap font: digits, space, . - + = : and the letters a d e g h s t
// (enough for "t = 1.234 s" and "theta = -12.34 deg"). Any other character throws
// std::invalid_argument. Glyphs are `scale` pixels per font pixel, 1 font pixel apart.
int text_width_px(std::string_view text, int scale);
constexpr int text_height_px(int scale) { return 7 * scale; }
void draw_text(RgbImage& image, int x, int y, std::string_view text, int scale,
               std::array<std::uint8_t, 3> color);

// The frame's caption in the top-left corner: time and pendulum angle on a light box, so it
// reads on any background and carries no hue the optical tracker could take for a marker.
void draw_time_angle(RgbImage& image, double t_s, double theta_deg);

}  // namespace gyrorig::renders
