#include "gyrorig/renders_gl/gif.hpp"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <thread>

namespace gyrorig::renders {
namespace {

struct Reader {
  const std::string* bytes;
  std::size_t pos = 0;
};

int read_bytes(GifFileType* gif, GifByteType* buf, int n) {
  auto* r = static_cast<Reader*>(gif->UserData);
  const std::size_t k =
      std::min<std::size_t>(static_cast<std::size_t>(n), r->bytes->size() - r->pos);
  std::memcpy(buf, r->bytes->data() + r->pos, k);
  r->pos += k;
  return static_cast<int>(k);
}

RgbImage stripes(int shift) {
  RgbImage img(16, 8);
  const std::uint8_t colours[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {250, 250, 250}};
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 16; ++x) {
      std::memcpy(img.at(x, y), colours[(x / 4 + shift) % 4], 3);
    }
  }
  return img;
}

TEST(Gif, FewColourFramesRoundTripThroughGiflibsDecoder) {
  const std::vector<RgbImage> frames = {stripes(0), stripes(1), stripes(2)};
  std::vector<GifFrame> q;
  for (const auto& f : frames) q.push_back(quantize_gif_frame(f));
  const std::string bytes = encode_gif(q, 7);
  ASSERT_EQ(bytes.substr(0, 6), "GIF89a");

  Reader r{&bytes};
  int error = 0;
  GifFileType* gif = DGifOpen(&r, read_bytes, &error);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  ASSERT_EQ(gif->ImageCount, 3);
  for (int i = 0; i < 3; ++i) {
    const SavedImage& s = gif->SavedImages[i];
    GraphicsControlBlock gcb;
    ASSERT_EQ(DGifSavedExtensionToGCB(gif, i, &gcb), GIF_OK);
    EXPECT_EQ(gcb.DelayTime, 7);
    const ColorMapObject* map = s.ImageDesc.ColorMap;
    ASSERT_NE(map, nullptr);
    // Four colours fit any palette exactly: every pixel comes back as it went in.
    for (int y = 0; y < 8; ++y) {
      for (int x = 0; x < 16; ++x) {
        const GifColorType c = map->Colors[s.RasterBits[y * 16 + x]];
        const std::uint8_t* want = frames[static_cast<std::size_t>(i)].at(x, y);
        EXPECT_EQ(c.Red, want[0]);
        EXPECT_EQ(c.Green, want[1]);
        EXPECT_EQ(c.Blue, want[2]);
      }
    }
  }
  DGifCloseFile(gif, &error);
}

TEST(Gif, RejectsBadInput) {
  EXPECT_THROW(encode_gif({}, 5), std::invalid_argument);
  std::vector<GifFrame> q = {quantize_gif_frame(stripes(0))};
  EXPECT_THROW(encode_gif(q, 0), std::invalid_argument);
  q.push_back(quantize_gif_frame(RgbImage(8, 8)));
  EXPECT_THROW(encode_gif(q, 5), std::invalid_argument);
}

// giflib's median cut keeps its sort axis in a static variable: quantising in several threads
// at once must still give each frame the palette and indices it gets alone.
TEST(Gif, QuantisingInParallelGivesTheSerialResult) {
  std::mt19937 rng(7);
  std::vector<RgbImage> frames;
  for (int f = 0; f < 4; ++f) {
    RgbImage img(160, 120);
    for (auto& v : img.rgb) v = static_cast<std::uint8_t>(rng());
    frames.push_back(std::move(img));
  }
  std::vector<GifFrame> serial;
  for (const auto& f : frames) serial.push_back(quantize_gif_frame(f));
  std::vector<std::vector<GifFrame>> parallel(frames.size());
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < frames.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 8; ++i) parallel[t].push_back(quantize_gif_frame(frames[t]));
    });
  }
  for (auto& t : threads) t.join();
  for (std::size_t t = 0; t < frames.size(); ++t) {
    for (const GifFrame& q : parallel[t]) {
      EXPECT_TRUE(q.palette_rgb == serial[t].palette_rgb) << "frame " << t;
      EXPECT_TRUE(q.indices == serial[t].indices) << "frame " << t;
    }
  }
}

}  // namespace
}  // namespace gyrorig::renders
