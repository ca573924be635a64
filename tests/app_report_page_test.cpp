// The report page as a reader sees it: rendered by headless Chromium, the table's header, the
// highlighted row and the embedded figure are on the screen, at the size asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/html_report.hpp"
#include "gyrorig/renders_gl/png.hpp"
#include "support/chromium.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig {
namespace {

using testing::pixels_of;

TEST(ReportPage, ChromiumShowsTheTableTheBestRowAndTheFigure) {
  const testing::TempDir tmp("report_page");
  const renders::RgbImage magenta(300, 150, {255, 0, 255});
  io::Report r;
  r.title = "report page test";
  io::ReportTable t{"ranked designs", {"point", "mass_kg", "err %"}, {}, {1}, {1, 2}};
  for (int k = 0; k < 4; ++k) t.rows.push_back({std::to_string(k), "0.1", "0.25"});
  r.sections.push_back(
      {"Designs", {"A paragraph."}, {t}, {{"a magenta figure", renders::encode_png(magenta), 0}}});
  const auto html = tmp.path() / "report.html";
  io::write_file_atomic(html, io::report_html(r));
  const auto shot = testing::screenshot(html, 1000, 900);
  ASSERT_FALSE(shot.empty()) << "headless chromium failed (scripts/setup.sh installs it)";
  const renders::RgbImage page = renders::read_png(shot);
  ASSERT_EQ(page.width, 1000);
  // The figure at its own size, whole (a border of 1 px is drawn around it, not over it).
  EXPECT_EQ(pixels_of(page, 255, 0, 255), 300u * 150u);
  // The header row (#1f77b4 behind white text) and the highlighted row (#fff3c4): each a
  // band across the table, hundreds of pixels, present only if the styled table rendered.
  EXPECT_GT(pixels_of(page, 0x1f, 0x77, 0xb4), 2000u);
  EXPECT_GT(pixels_of(page, 0xff, 0xf3, 0xc4), 2000u);
}

// A sweep's ranked table (scenes/sweeps/references.yaml's: three dotted keys and the ranking's
// interval columns) at a common 1280 px window: the keys wrap at their dots and underscores,
// so the table fits the page instead of running off its right edge, as it did before.
TEST(ReportPage, ATableOfLongKeysFitsThePage) {
  const testing::TempDir tmp("report_page_wide");
  io::Report r;
  r.title = "wide table";
  const std::vector<std::string> header = {"rank",
                                           "point",
                                           "sensors.pot_static.accelerometer.reference",
                                           "sensors.pot_static.angle_setting_std_deg",
                                           "calibrate.zero_rate_scale",
                                           "ok",
                                           "failed",
                                           "objective",
                                           "95 % interval",
                                           "difference to the best",
                                           "its 95 % interval",
                                           "told from the best"};
  const std::vector<std::string> row = {"2",
                                        "8",
                                        "accelerometer",
                                        "0.25",
                                        "true",
                                        "10",
                                        "0",
                                        "0.007712",
                                        "0.004992 ... 0.01043",
                                        "0.0005979",
                                        "-0.003324 ... 0.00452",
                                        "no"};
  io::ReportTable t{"ranked designs", header, {row}, {}, {0, 1, 5, 6, 7, 8, 9, 10, 11}};
  r.sections.push_back({"Designs", {}, {t}, {}});
  const auto html = tmp.path() / "report.html";
  io::write_file_atomic(html, io::report_html(r));
  const auto shot = testing::screenshot(html, 1280, 600);
  ASSERT_FALSE(shot.empty()) << "headless chromium failed (scripts/setup.sh installs it)";
  const renders::RgbImage page = renders::read_png(shot);
  // The header band's rightmost pixel: inside the page's right margin, not at its edge.
  int right = -1;
  for (int y = 0; y < page.height; ++y) {
    for (int x = 0; x < page.width; ++x) {
      const std::uint8_t* p = page.at(x, y);
      if (p[0] == 0x1f && p[1] == 0x77 && p[2] == 0xb4) right = std::max(right, x);
    }
  }
  ASSERT_GE(right, 0) << "no table header on the page";
  EXPECT_LT(right, page.width - 10);
}

}  // namespace
}  // namespace gyrorig
