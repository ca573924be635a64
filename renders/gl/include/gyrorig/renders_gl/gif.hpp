#pragma once
// Animated GIF through giflib (libgif-dev): each frame quantised to its own 256-colour
// palette (giflib's median cut, deterministic), looping forever.
#include <cstdint>
#include <string>
#include <vector>

#include "gyrorig/renders/image.hpp"

namespace gyrorig::renders {

struct GifFrame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> palette_rgb;  // up to 256 entries, 3 bytes each
  std::vector<std::uint8_t> indices;      // one per pixel, top row first
};

// Thread-safe (giflib's own quantiser is not, so that step runs one frame at a time): frames
// may be quantised in parallel, then encoded in order.
GifFrame quantize_gif_frame(const RgbImage& image);

// The GIF file's bytes; `delay_cs` hundredths of a second between frames (GIF's unit).
std::string encode_gif(const std::vector<GifFrame>& frames, int delay_cs);

}  // namespace gyrorig::renders
