#include "gyrorig/core/input_limits.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "gyrorig/core/error.hpp"

namespace gyrorig::core {

namespace fs = std::filesystem;

std::string format_bytes(std::uintmax_t bytes) {
  static const char* const kUnits[] = {"bytes", "KiB", "MiB", "GiB"};
  int unit = 0;
  while (unit < 3 && bytes >= 1024 && bytes % 1024 == 0) {
    bytes /= 1024;
    ++unit;
  }
  return std::to_string(bytes) + " " + kUnits[unit];
}

std::uint64_t memory_limit_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  std::uint64_t limit = pages > 0 && page > 0
                            ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
                            : UINT64_MAX;
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit r {};
    if (::getrlimit(resource, &r) == 0 && r.rlim_cur != RLIM_INFINITY)
      limit = std::min<std::uint64_t>(limit, r.rlim_cur);
  }
  return limit;
}

std::string memory_problem(std::uint64_t bytes) {
  const std::uint64_t limit = memory_limit_bytes();
  if (bytes <= limit) return {};
  const double gib = 1024.0 * 1024.0 * 1024.0;
  char text[160];
  std::snprintf(text, sizeof text,
                "needs about %.1f GiB at once, more than the %.1f GiB this process may use (the "
                "machine's memory, or less under ulimit -v)",
                static_cast<double>(bytes) / gib, static_cast<double>(limit) / gib);
  return text;
}

std::string input_file_problem(const fs::path& file, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) return "not found";
  // /dev/zero or a FIFO would be read for ever; a folder cannot be read at all.
  if (fs::is_directory(st)) return "is a folder, not a file";
  if (!fs::is_regular_file(st)) return "is not a regular file (a device, FIFO or socket)";
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) return "its size cannot be read (" + ec.message() + ")";
  if (size > max_bytes) {
    return "is " + std::to_string(size) + " bytes, more than the limit of " +
           format_bytes(max_bytes) + " for this kind of file (docs/formats.md, Limits)";
  }
  return {};
}

std::string read_input_file(const fs::path& file, std::uintmax_t max_bytes,
                            const std::string& what_to_do) {
  if (const std::string why = input_file_problem(file, max_bytes); !why.empty()) {
    throw InputError(Where{file.string(), 0, ""}, why + "; " + what_to_do);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(Where{file.string(), 0, ""}, "cannot be read; " + what_to_do);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // The file may have grown since it was measured: the limit holds for what was read.
  if (text.size() > max_bytes) {
    throw InputError(Where{file.string(), 0, ""},
                     "grew past the limit of " + format_bytes(max_bytes) + " while being read");
  }
  return text;
}

namespace {

// The length of the UTF-8 sequence at text[i], or 0 if it is not a valid one (RFC 3629).
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char lead = b(0);
  if (lead < 0x80) return 1;
  std::size_t len = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    len = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    len = 3;
    if (lead == 0xE0) lo = 0xA0;  // overlong
    if (lead == 0xED) hi = 0x9F;  // surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    len = 4;
    if (lead == 0xF0) lo = 0x90;  // overlong
    if (lead == 0xF4) hi = 0x8F;  // past U+10FFFF
  } else {
    return 0;
  }
  if (i + len > text.size() || b(1) < lo || b(1) > hi) return 0;
  for (std::size_t k = 2; k < len; ++k) {
    if (b(k) < 0x80 || b(k) > 0xBF) return 0;
  }
  return len;
}

}  // namespace

std::string utf8_problem(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t len = utf8_length(text, i);
    if (len == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[i]));
      return "byte " + std::string(hex) + " at offset " + std::to_string(i) + " is not UTF-8";
    }
    i += len;
  }
  return {};
}

std::string cut(std::string_view text) {
  std::string out;
  std::size_t chars = 0, i = 0;
  for (; i < text.size() && chars < kMaxEchoChars; ++chars) {
    // A UTF-8 sequence is copied whole: its lead byte says how long it is.
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t len = lead < 0xC0 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
    out.append(text.substr(i, len));
    i += len;
  }
  if (i < text.size()) out += "…";
  return out;
}

std::string excerpt(std::string_view text) {
  // Appended: GCC 12 warns falsely (-Wrestrict) on chained string operator+.
  return std::string("'").append(cut(text)).append("'");
}

}  // namespace gyrorig::core
