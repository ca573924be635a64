#pragma once
// A page as a reader sees it: headless Chromium (Debian's chromium, scripts/setup.sh) takes a
// screenshot of a local HTML file, which the test reads back as pixels.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "gyrorig/renders/image.hpp"

namespace gyrorig::testing {

// Returns the screenshot's path (beside the page), or "" if Chromium failed.
inline std::filesystem::path screenshot(const std::filesystem::path& html, int width_px,
                                        int height_px) {
  const auto png = html.parent_path() / (html.stem().string() + "_screenshot.png");
  const std::string cmd =
      "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
      "--window-size=" +
      std::to_string(width_px) + "," + std::to_string(height_px) + " --screenshot=" + png.string() +
      " file://" + std::filesystem::absolute(html).string() + " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(png)) return {};
  return png;
}

// How many pixels of the image have exactly this colour.
inline std::size_t pixels_of(const renders::RgbImage& im, int r, int g, int b) {
  std::size_t n = 0;
  for (std::size_t k = 0; k + 2 < im.rgb.size(); k += 3)
    if (im.rgb[k] == r && im.rgb[k + 1] == g && im.rgb[k + 2] == b) ++n;
  return n;
}

}  // namespace gyrorig::testing
