// The report page as a reader sees it: rendered by headless Chromium, the table's header, the
// highlighted row and the embedded figure are on the screen, at the size asked for.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace gyrorig
