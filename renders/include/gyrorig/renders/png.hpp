#pragma once
#include <filesystem>
#include <string>
#include <string_view>

#include "gyrorig/renders/image.hpp"

namespace gyrorig::renders {

// zlib level 0-9 and the PNG row filter. Rendered frames are large flat areas with smooth
// shading: level 1 with the Sub filter encodes 640x480 in a few milliseconds at about the
// size of level 6 (see docs/performance.md, "Rendering").
enum class PngFilter { kNone, kSub, kUp, kPaeth, kAdaptive };
struct PngOptions {
  int level = 1;
  PngFilter filter = PngFilter::kSub;
};

// The PNG file's bytes. Deterministic: no time stamp or text chunks.
std::string encode_png(const RgbImage& image, const PngOptions& options = {});
// An 8-bit RGB or RGBA PNG (alpha dropped); throws std::runtime_error on anything else.
RgbImage decode_png(std::string_view bytes);
RgbImage read_png(const std::filesystem::path& path);

}  // namespace gyrorig::renders
