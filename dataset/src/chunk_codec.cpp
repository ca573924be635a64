#include "chunk_codec.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "gyrorig/io/crc32.hpp"

namespace gyrorig::dataset::codec {

namespace {

struct CompressorFree {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};
struct DecompressorFree {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

// One per thread: a compressor holds its own working memory and is not thread-safe.
libdeflate_compressor& compressor() {
  thread_local std::unique_ptr<libdeflate_compressor, CompressorFree> c(
      libdeflate_alloc_compressor(kDeflateLevel));
  if (!c) throw std::bad_alloc();
  return *c;
}

libdeflate_decompressor& decompressor() {
  thread_local std::unique_ptr<libdeflate_decompressor, DecompressorFree> d(
      libdeflate_alloc_decompressor());
  if (!d) throw std::bad_alloc();
  return *d;
}

// HDF5's shuffle: byte j of every element together, j = 0 .. element_size - 1.
void shuffle_bytes(const unsigned char* in, std::size_t n, std::size_t size, unsigned char* out) {
  for (std::size_t j = 0; j < size; ++j)
    for (std::size_t i = 0; i < n; ++i) out[j * n + i] = in[i * size + j];
}

void unshuffle_bytes(const unsigned char* in, std::size_t n, std::size_t size, unsigned char* out) {
  for (std::size_t j = 0; j < size; ++j)
    for (std::size_t i = 0; i < n; ++i) out[i * size + j] = in[j * n + i];
}

}  // namespace

std::size_t chunk_elements(std::size_t n) {
  return std::max<std::size_t>(1, std::min(n, kChunkElements));
}

std::vector<std::string> encode(const void* data, std::size_t n, std::size_t element_size,
                                bool shuffle) {
  const std::size_t per = chunk_elements(n), bytes = per * element_size;
  std::vector<unsigned char> whole(bytes), shuffled(bytes);
  std::vector<std::string> chunks;
  const auto* in = static_cast<const unsigned char*>(data);
  for (std::size_t first = 0; first < n; first += per) {
    const std::size_t m = std::min(per, n - first);
    std::memcpy(whole.data(), in + first * element_size, m * element_size);
    std::fill(whole.begin() + static_cast<std::ptrdiff_t>(m * element_size), whole.end(), 0);
    const unsigned char* src = whole.data();
    if (shuffle && element_size > 1) {
      shuffle_bytes(whole.data(), per, element_size, shuffled.data());
      src = shuffled.data();
    }
    std::string out(libdeflate_zlib_compress_bound(&compressor(), bytes), '\0');
    const std::size_t size =
        libdeflate_zlib_compress(&compressor(), src, bytes, out.data(), out.size());
    if (size == 0) throw std::runtime_error("libdeflate: a chunk did not fit its bound");
    out.resize(size);
    chunks.push_back(std::move(out));
  }
  return chunks;
}

void check_inflatable(std::size_t compressed, std::size_t bytes, const std::string& what) {
  // Deflate packs at most about 1032 bytes into one.
  if (bytes / kMaxInflateRatio > compressed + 1) {
    throw std::runtime_error(what + ": a chunk of " + std::to_string(compressed) +
                             " bytes cannot inflate to " + std::to_string(bytes));
  }
}

void decode_into(const std::vector<std::string>& chunks, std::size_t n, std::size_t element_size,
                 bool shuffle, const std::string& what, unsigned char* out) {
  const std::size_t per = chunk_elements(n), bytes = per * element_size;
  if (chunks.size() != (n + per - 1) / per) {
    throw std::runtime_error(what + ": " + std::to_string(chunks.size()) + " chunks for " +
                             std::to_string(n) + " elements");
  }
  for (const auto& c : chunks) check_inflatable(c.size(), bytes, what);
  std::vector<unsigned char> inflated(bytes), plain(shuffle && element_size > 1 ? bytes : 0);
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    std::size_t got = 0;
    if (libdeflate_zlib_decompress(&decompressor(), chunks[c].data(), chunks[c].size(),
                                   inflated.data(), bytes, &got) != LIBDEFLATE_SUCCESS ||
        got != bytes) {
      throw std::runtime_error(what + ": chunk " + std::to_string(c) + " does not inflate");
    }
    const unsigned char* src = inflated.data();
    if (!plain.empty()) {
      unshuffle_bytes(inflated.data(), per, element_size, plain.data());
      src = plain.data();
    }
    const std::size_t m = std::min(per, n - c * per);
    std::memcpy(out + c * per * element_size, src, m * element_size);
  }
}

std::vector<std::string> encode_frames(const std::uint8_t* rgb, std::size_t frames,
                                       std::size_t frame_bytes) {
  std::vector<std::string> chunks;
  for (std::size_t k = 0; k < frames; ++k)
    chunks.push_back(encode(rgb + k * frame_bytes, 1, frame_bytes, false).front());
  return chunks;
}

std::uint32_t crc32(std::string_view bytes) { return io::crc32(bytes); }

}  // namespace gyrorig::dataset::codec
