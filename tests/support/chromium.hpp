#pragma once
// A page as a reader sees it: headless Chromium (Debian's chromium, scripts/setup.sh) takes a
// screenshot of a local HTML file, which the test reads back as pixels.
#include <cstdlib>
#include <filesystem>
#include <string>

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

}  // namespace gyrorig::testing
