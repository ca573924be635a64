#include "gyrorig/io/crc32.hpp"

#include <libdeflate.h>

#include <cstdio>

namespace gyrorig::io {

std::uint32_t crc32(std::string_view bytes) {
  return libdeflate_crc32(0, bytes.data(), bytes.size());
}

std::string crc32_hex(std::string_view bytes) {
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(crc32(bytes)));
  return hex;
}

}  // namespace gyrorig::io
