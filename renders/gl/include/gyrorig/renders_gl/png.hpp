#pragma once
#include <filesystem>
#include <string>
#include <string_view>

#include "gyrorig/renders/image.hpp"

namespace gyrorig::renders {

// zlib level 0-9 and the PNG row filter. Rendered frames are large flat areas: with no
// filter, levels 1 to 3 encode a 640x480 frame in about 1.3 ms to about 15-17 kB, where the
// adaptive filter costs 4 times as long for no smaller file and level 6 twice as long for
// a third less (docs/performance.md, "Rendering"). The frames use level 3, no filter.
enum class PngFilter { kNone, kSub, kUp, kPaeth, kAdaptive };
struct PngOptions {
  int level = 3;
  PngFilter filter = PngFilter::kNone;
};

// The PNG file's bytes. Deterministic: no time stamp or text chunks.
std::string encode_png(const RgbImage& image, const PngOptions& options = {});
// An 8-bit RGB or RGBA PNG (alpha dropped); throws std::runtime_error on anything else.
RgbImage decode_png(std::string_view bytes);
RgbImage read_png(const std::filesystem::path& path);

}  // namespace gyrorig::renders
