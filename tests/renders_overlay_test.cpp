#include "gyrorig/renders/overlay.hpp"

#include <gtest/gtest.h>

namespace gyrorig::renders {
namespace {

TEST(Overlay, DrawsTheGlyphBitmapAtItsPlace) {
  RgbImage img(20, 10, {255, 255, 255});
  draw_text(img, 2, 1, "1", 1, {0, 0, 0});
  // '1' is 0x04 0x0C 0x04 0x04 0x04 0x04 0x0E: column 2 is set on every row, (1, 1) only on
  // row 1, and the bottom row is three wide.
  for (int r = 0; r < 7; ++r) EXPECT_EQ(img.at(2 + 2, 1 + r)[0], 0) << r;
  EXPECT_EQ(img.at(2 + 1, 1 + 1)[0], 0);
  EXPECT_EQ(img.at(2 + 1, 1 + 0)[0], 255);
  EXPECT_EQ(img.at(2 + 1, 1 + 6)[0], 0);
  EXPECT_EQ(img.at(2 + 3, 1 + 6)[0], 0);
  EXPECT_EQ(img.at(2 + 4, 1 + 6)[0], 255);
  EXPECT_EQ(img.at(2 + 0, 1 + 3)[0], 255);
}

TEST(Overlay, WidthAndUnknownCharacters) {
  EXPECT_EQ(text_width_px("12", 1), 11);
  EXPECT_EQ(text_width_px("12", 2), 22);
  RgbImage img(10, 10);
  EXPECT_THROW(draw_text(img, 0, 0, "X", 1, {0, 0, 0}), std::invalid_argument);
  // Drawing off the image edge clips instead of writing out of bounds.
  draw_text(img, 8, 8, "88", 2, {255, 0, 0});
}

TEST(Overlay, CaptionIsGreyOnly) {
  // The optical tracker finds markers by hue; the caption must add none.
  RgbImage img(320, 240, {128, 128, 128});
  draw_time_angle(img, 12.345, -38.5);
  int changed = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      EXPECT_TRUE(p[0] == p[1] && p[1] == p[2]);
      changed += p[0] != 128;
    }
  }
  EXPECT_GT(changed, 500);
}

}  // namespace
}  // namespace gyrorig::renders
