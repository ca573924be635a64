#include "gyrorig/renders/image.hpp"

#include <gtest/gtest.h>

namespace gyrorig::renders {
namespace {

TEST(Image, DownsampleAveragesEachBlockAndRoundsToNearest) {
  RgbImage img(4, 2);
  // Left 2x2 block: red 0, 1, 2, 2 -> mean 1.25 -> 1; right block: 10, 11, 11, 11 -> 10.75 -> 11.
  const int red[2][4] = {{0, 1, 10, 11}, {2, 2, 11, 11}};
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      img.at(x, y)[0] = static_cast<std::uint8_t>(red[y][x]);
      img.at(x, y)[1] = 255;
      img.at(x, y)[2] = static_cast<std::uint8_t>(x * 50);
    }
  }
  const RgbImage out = downsample(img, 2);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  EXPECT_EQ(out.at(0, 0)[0], 1);
  EXPECT_EQ(out.at(1, 0)[0], 11);
  EXPECT_EQ(out.at(0, 0)[1], 255);
  EXPECT_EQ(out.at(0, 0)[2], 25);   // (0 + 50) * 2 / 4
  EXPECT_EQ(out.at(1, 0)[2], 125);  // (100 + 150) * 2 / 4
  EXPECT_THROW(downsample(img, 3), std::invalid_argument);
}

TEST(Image, ContactSheetPlacesTilesRowByRow) {
  std::vector<RgbImage> tiles;
  for (int i = 0; i < 5; ++i) {
    tiles.emplace_back(3, 2, std::array<std::uint8_t, 3>{static_cast<std::uint8_t>(10 * i), 0, 0});
  }
  const RgbImage sheet = contact_sheet(tiles, 3, 1, {255, 255, 255});
  EXPECT_EQ(sheet.width, 3 * 3 + 4);
  EXPECT_EQ(sheet.height, 2 * 2 + 3);
  EXPECT_EQ(sheet.at(0, 0)[0], 255);  // gap
  EXPECT_EQ(sheet.at(1, 1)[0], 0);    // tile 0
  EXPECT_EQ(sheet.at(5, 1)[0], 10);   // tile 1
  EXPECT_EQ(sheet.at(9, 2)[0], 20);   // tile 2
  EXPECT_EQ(sheet.at(1, 4)[0], 30);   // tile 3, second row
  EXPECT_EQ(sheet.at(9, 4)[0], 255);  // no sixth tile: background
  tiles.emplace_back(2, 2);
  EXPECT_THROW(contact_sheet(tiles, 3, 1, {0, 0, 0}), std::invalid_argument);
}

TEST(Image, ColoursToBytesClampAndRound) {
  const auto b = to_bytes({-0.1, 0.5, 1.7});
  EXPECT_EQ(b[0], 0);
  EXPECT_EQ(b[1], 128);
  EXPECT_EQ(b[2], 255);
}

}  // namespace
}  // namespace gyrorig::renders
