#pragma once
// A column's HDF5 chunks compressed away from the file's one writer: HDF5's shuffle filter
// and its deflate filter's zlib stream, made with libdeflate (several times zlib's speed at
// the same ratio) on the thread that computed the trial. Written with H5Dwrite_chunk into a
// dataset whose filters say shuffle + deflate, any HDF5 reader (h5py, h5dump) inflates them
// with its own zlib. The bytes depend on the values alone, so the file does not depend on
// which thread compressed a chunk.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gyrorig::dataset::codec {

// Elements per chunk of a 1-D column: large enough for deflate, small enough to read a window.
inline constexpr std::size_t kChunkElements = 65536;
inline constexpr int kDeflateLevel = 1;  // most of level 9's ratio on shuffled doubles, fast

// The chunk length HDF5 is told for `n` elements (every chunk but a dataset's last is full).
std::size_t chunk_elements(std::size_t n);

// `n` elements of `element_size` bytes as chunks of chunk_elements(n): the last one padded
// with zero bytes to a whole chunk (as HDF5 stores an edge chunk), each byte-shuffled when
// `shuffle` and then zlib-deflated.
std::vector<std::string> encode(const void* data, std::size_t n, std::size_t element_size,
                                bool shuffle);

// Deflate's largest ratio (258-byte matches in about 2 bits each), with margin.
inline constexpr std::size_t kMaxInflateRatio = 1100;

// The inverse: `n` elements back from encode's chunks into `out` (n * element_size bytes).
// Throws std::runtime_error naming `what` for a chunk that does not inflate to a whole chunk,
// or one too small to (checked before anything is inflated).
void decode_into(const std::vector<std::string>& chunks, std::size_t n, std::size_t element_size,
                 bool shuffle, const std::string& what, unsigned char* out);

// Throws std::runtime_error naming `what` if a chunk of `compressed` bytes cannot inflate to
// `bytes` (deflate's ratio): checked before anything that size is allocated.
void check_inflatable(std::size_t compressed, std::size_t bytes, const std::string& what);

// Frames of `frame_bytes` each, one deflated chunk per frame (a reader takes one frame
// without inflating the others).
std::vector<std::string> encode_frames(const std::uint8_t* rgb, std::size_t frames,
                                       std::size_t frame_bytes);

// CRC-32 (zlib's), for frames of the record files: io::crc32, the one the sweep's journal uses.
std::uint32_t crc32(std::string_view bytes);

}  // namespace gyrorig::dataset::codec
