#include "gyrorig/renders/image.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gyrorig::renders {

RgbImage::RgbImage(int w, int h, std::array<std::uint8_t, 3> fill) : width(w), height(h) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("renders: an image needs a positive size");
  rgb.resize(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill[0];
    rgb[i + 1] = fill[1];
    rgb[i + 2] = fill[2];
  }
}

RgbImage downsample(const RgbImage& image, int factor) {
  if (factor < 1 || image.width % factor != 0 || image.height % factor != 0) {
    throw std::invalid_argument("renders: downsample factor must divide the image size");
  }
  if (factor == 1) return image;
  RgbImage out(image.width / factor, image.height / factor);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint8_t* src = image.at(x * factor, y * factor + dy);
        for (int dx = 0; dx < factor; ++dx) {
          sum[0] += src[3 * dx];
          sum[1] += src[3 * dx + 1];
          sum[2] += src[3 * dx + 2];
        }
      }
      std::uint8_t* dst = out.at(x, y);
      for (int c = 0; c < 3; ++c) dst[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

RgbImage contact_sheet(const std::vector<RgbImage>& tiles, int columns, int gap_px,
                       std::array<std::uint8_t, 3> background) {
  if (tiles.empty()) throw std::invalid_argument("renders: a contact sheet needs tiles");
  if (columns < 1 || gap_px < 0) throw std::invalid_argument("renders: bad contact sheet grid");
  const int tw = tiles.front().width, th = tiles.front().height;
  const int n = static_cast<int>(tiles.size());
  const int cols = std::min(columns, n);
  const int rows = (n + cols - 1) / cols;
  RgbImage out(cols * tw + (cols + 1) * gap_px, rows * th + (rows + 1) * gap_px, background);
  for (int i = 0; i < n; ++i) {
    const RgbImage& t = tiles[static_cast<std::size_t>(i)];
    if (t.width != tw || t.height != th) {
      throw std::invalid_argument("renders: contact sheet tiles differ in size");
    }
    const int x0 = gap_px + (i % cols) * (tw + gap_px);
    const int y0 = gap_px + (i / cols) * (th + gap_px);
    for (int y = 0; y < th; ++y) std::copy_n(t.at(0, y), 3 * tw, out.at(x0, y0 + y));
  }
  return out;
}

std::array<std::uint8_t, 3> to_bytes(const std::array<double, 3>& rgb) {
  std::array<std::uint8_t, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    out[i] = static_cast<std::uint8_t>(std::lround(std::clamp(rgb[i], 0.0, 1.0) * 255.0));
  }
  return out;
}

}  // namespace gyrorig::renders
