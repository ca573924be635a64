#include "gyrorig/renders_gl/gif.hpp"

#include <gif_lib.h>

#include <mutex>
#include <stdexcept>

namespace gyrorig::renders {

namespace {

int append_bytes(GifFileType* gif, const GifByteType* data, int length) {
  static_cast<std::string*>(gif->UserData)
      ->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(length));
  return length;
}

// Closes the file on every path, so a throw leaks nothing.
struct GifCloser {
  GifFileType* gif;
  ~GifCloser() {
    if (gif != nullptr) EGifCloseFile(gif, nullptr);
  }
};

void check(int status, GifFileType* gif, const char* what) {
  if (status != GIF_OK) {
    throw std::runtime_error(std::string("renders: giflib failed to ") + what + ": " +
                             GifErrorString(gif->Error));
  }
}

}  // namespace

GifFrame quantize_gif_frame(const RgbImage& image) {
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  std::vector<GifByteType> r(n), g(n), b(n);
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = image.rgb[3 * i];
    g[i] = image.rgb[3 * i + 1];
    b[i] = image.rgb[3 * i + 2];
  }
  GifFrame out;
  out.width = image.width;
  out.height = image.height;
  out.indices.resize(n);
  std::vector<GifColorType> map(256);
  int size = 256;
  {
    // giflib's median cut keeps the axis its qsort compares on in a static variable: two
    // frames quantised at once would sort by each other's axis.
    static std::mutex giflib_quantizer;
    const std::lock_guard<std::mutex> lock(giflib_quantizer);
    if (GifQuantizeBuffer(static_cast<unsigned>(image.width), static_cast<unsigned>(image.height),
                          &size, r.data(), g.data(), b.data(), out.indices.data(),
                          map.data()) != GIF_OK) {
      throw std::runtime_error("renders: giflib could not quantise a frame");
    }
  }
  // giflib's median cut works on 5 bits a channel and reports its boxes' colours at that
  // precision (255 comes back as 248); each palette entry becomes the rounded mean of the
  // pixels mapped to it instead, exact whenever a frame has at most 256 colours.
  std::vector<std::uint64_t> sum(3 * 256, 0), count(256, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = out.indices[i];
    ++count[k];
    for (std::size_t c = 0; c < 3; ++c) sum[3 * k + c] += image.rgb[3 * i + c];
  }
  out.palette_rgb.assign(3 * 256, 0);  // GIF colour tables are powers of two: pad to 256
  for (std::size_t k = 0; k < static_cast<std::size_t>(size); ++k) {
    for (std::size_t c = 0; c < 3; ++c) {
      const std::uint8_t box = c == 0 ? map[k].Red : c == 1 ? map[k].Green : map[k].Blue;
      out.palette_rgb[3 * k + c] =
          count[k] ? static_cast<std::uint8_t>((sum[3 * k + c] + count[k] / 2) / count[k]) : box;
    }
  }
  return out;
}

std::string encode_gif(const std::vector<GifFrame>& frames, int delay_cs) {
  if (frames.empty()) throw std::invalid_argument("renders: a GIF needs at least one frame");
  if (delay_cs < 1 || delay_cs > 65535) {
    throw std::invalid_argument("renders: GIF frame delay must be 1 to 65535 cs");
  }
  std::string out;
  int error = 0;
  GifFileType* gif = EGifOpen(&out, append_bytes, &error);
  if (gif == nullptr) {
    throw std::runtime_error(std::string("renders: giflib could not start a GIF: ") +
                             GifErrorString(error));
  }
  GifCloser closer{gif};
  EGifSetGifVersion(gif, true);  // GIF89a: delays and looping
  const int w = frames.front().width, h = frames.front().height;
  check(EGifPutScreenDesc(gif, w, h, 8, 0, nullptr), gif, "write the screen");
  // NETSCAPE2.0 application block: loop forever.
  const GifByteType app[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
  const GifByteType loop[] = {1, 0, 0};
  check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE), gif, "write the loop block");
  check(EGifPutExtensionBlock(gif, sizeof app, app), gif, "write the loop block");
  check(EGifPutExtensionBlock(gif, sizeof loop, loop), gif, "write the loop block");
  check(EGifPutExtensionTrailer(gif), gif, "write the loop block");
  for (const GifFrame& f : frames) {
    if (f.width != w || f.height != h || f.palette_rgb.size() != 3 * 256) {
      throw std::invalid_argument("renders: GIF frames differ in size");
    }
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.UserInputFlag = false;
    gcb.DelayTime = delay_cs;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, ext), gif, "write a frame delay");
    std::vector<GifColorType> colors(256);
    for (std::size_t i = 0; i < 256; ++i) {
      colors[i] = {f.palette_rgb[3 * i], f.palette_rgb[3 * i + 1], f.palette_rgb[3 * i + 2]};
    }
    ColorMapObject* map = GifMakeMapObject(256, colors.data());
    const int status = EGifPutImageDesc(gif, 0, 0, w, h, false, map);
    GifFreeMapObject(map);  // giflib copied it
    check(status, gif, "write a frame header");
    for (int y = 0; y < h; ++y) {
      check(
          EGifPutLine(
              gif, const_cast<GifByteType*>(f.indices.data() + static_cast<std::size_t>(y) * w), w),
          gif, "write a frame");
    }
  }
  closer.gif = nullptr;
  if (EGifCloseFile(gif, &error) != GIF_OK) {
    throw std::runtime_error(std::string("renders: giflib could not finish the GIF: ") +
                             GifErrorString(error));
  }
  return out;
}

}  // namespace gyrorig::renders
