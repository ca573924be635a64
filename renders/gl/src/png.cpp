#include "gyrorig/renders_gl/png.hpp"

#include <png.h>

#include <csetjmp>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace gyrorig::renders {

namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void no_flush(png_structp) {}

int filter_flag(PngFilter f) {
  switch (f) {
    case PngFilter::kNone:
      return PNG_FILTER_NONE;
    case PngFilter::kSub:
      return PNG_FILTER_SUB;
    case PngFilter::kUp:
      return PNG_FILTER_UP;
    case PngFilter::kPaeth:
      return PNG_FILTER_PAETH;
    case PngFilter::kAdaptive:
      return PNG_ALL_FILTERS;
  }
  return PNG_ALL_FILTERS;
}

// libpng reports errors by longjmp; this function holds no object with a destructor between
// setjmp and the calls that may jump, so nothing leaks or is skipped.
bool encode_into(const RgbImage& image, const PngOptions& options, std::string* out,
                 const char** error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) {
    *error = "cannot create the PNG writer";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    *error = "libpng failed while encoding";
    return false;
  }
  png_set_write_fn(png, out, append_bytes, no_flush);
  png_set_compression_level(png, options.level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filter_flag(options.filter));
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string encode_png(const RgbImage& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height) {
    throw std::invalid_argument("renders: encode_png needs a non-empty RGB image");
  }
  if (options.level < 0 || options.level > 9) {
    throw std::invalid_argument("renders: PNG compression level must be 0 to 9");
  }
  std::string out;
  out.reserve(image.rgb.size() / 4);
  const char* error = nullptr;
  if (!encode_into(image, options, &out, &error)) throw std::runtime_error(error);
  return out;
}

RgbImage decode_png(std::string_view bytes) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, bytes.data(), bytes.size())) {
    throw std::runtime_error(std::string("renders: not a readable PNG: ") + img.message);
  }
  if ((img.format & PNG_FORMAT_FLAG_COLORMAP) == 0 &&
      PNG_IMAGE_SAMPLE_COMPONENT_SIZE(img.format) != 1) {
    png_image_free(&img);
    throw std::runtime_error("renders: only 8-bit PNG images are read");
  }
  img.format = PNG_FORMAT_RGB;
  RgbImage out(static_cast<int>(img.width), static_cast<int>(img.height));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("renders: PNG decoding failed: ") + img.message);
  }
  return out;
}

RgbImage read_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("renders: cannot open " + path.string());
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_png(bytes);
}

}  // namespace gyrorig::renders
