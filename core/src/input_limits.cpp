#include "gyrorig/core/input_limits.hpp"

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

std::string excerpt(std::string_view text) {
  std::string out = "'";
  std::size_t chars = 0, i = 0;
  for (; i < text.size() && chars < kMaxEchoChars; ++chars) {
    // A UTF-8 sequence is copied whole: its lead byte says how long it is.
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t len = lead < 0xC0 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
    out.append(text.substr(i, len));
    i += len;
  }
  if (i < text.size()) out += "…";
  out += "'";
  return out;
}

}  // namespace gyrorig::core
