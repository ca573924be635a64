#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace gyrorig::renders {

// 8-bit RGB, row-major, top row first (the PNG order); pixel (x, y) at 3 * (y * width + x).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  RgbImage() = default;
  RgbImage(int w, int h, std::array<std::uint8_t, 3> fill = {0, 0, 0});
  std::uint8_t* at(int x, int y) {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
  }
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
  }
};

// Box filter by an integer factor (width and height must be multiples of it), rounding to
// nearest: deterministic, the same bytes on every machine.
RgbImage downsample(const RgbImage& image, int factor);

// Tiles in a grid of `columns`, row by row, `gap_px` of `background` between and around them.
// Every tile must have the same size.
RgbImage contact_sheet(const std::vector<RgbImage>& tiles, int columns, int gap_px,
                       std::array<std::uint8_t, 3> background);

// A colour in [0, 1] per channel as bytes (clamped, rounded).
std::array<std::uint8_t, 3> to_bytes(const std::array<double, 3>& rgb);

}  // namespace gyrorig::renders
