#include "gyrorig/renders_gl/png.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gyrorig::renders {
namespace {

RgbImage sample_image() {
  RgbImage img(37, 23);  // odd sizes: no row padding assumptions
  std::mt19937 rng(7);
  for (auto& b : img.rgb) b = static_cast<std::uint8_t>(rng() & 0xFF);
  for (int x = 0; x < 37; ++x) img.at(x, 5)[0] = 200;  // a flat run
  return img;
}

TEST(Png, EveryFilterAndLevelRoundTripsExactly) {
  const RgbImage img = sample_image();
  for (PngFilter f : {PngFilter::kNone, PngFilter::kSub, PngFilter::kUp, PngFilter::kPaeth,
                      PngFilter::kAdaptive}) {
    for (int level : {0, 1, 6, 9}) {
      const std::string bytes = encode_png(img, {level, f});
      ASSERT_EQ(bytes.substr(1, 3), "PNG");
      const RgbImage back = decode_png(bytes);
      EXPECT_EQ(back.width, img.width);
      EXPECT_EQ(back.height, img.height);
      EXPECT_EQ(back.rgb, img.rgb) << "level " << level;
    }
  }
}

TEST(Png, EncodingIsDeterministic) {
  const RgbImage img = sample_image();
  EXPECT_EQ(encode_png(img), encode_png(img));
}

TEST(Png, RejectsBadInput) {
  EXPECT_THROW(decode_png("not a png"), std::runtime_error);
  EXPECT_THROW(encode_png(RgbImage{}), std::invalid_argument);
  EXPECT_THROW(encode_png(sample_image(), {10, PngFilter::kSub}), std::invalid_argument);
  EXPECT_THROW(read_png("/nonexistent/frame.png"), std::runtime_error);
}

}  // namespace
}  // namespace gyrorig::renders
