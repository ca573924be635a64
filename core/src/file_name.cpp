#include "gyrorig/core/file_name.hpp"

namespace gyrorig::core {

std::string plain_file_name_problem(std::string_view name) {
  if (name.empty()) return "must not be empty (it names a file or folder)";
  if (name.size() > 128) return "must be at most 128 characters (it names a file or folder)";
  if (name == "." || name == "..") return "must not be '.' or '..' (it names a file or folder)";
  if (name.front() == '-') return "must not start with '-' (it names a file or folder)";
  for (const char c : name) {
    if (c == '/' || c == '\\') {
      return "must be a plain file name, without '/' or '\\' (it names a file or folder)";
    }
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      return "must not hold control characters (it names a file or folder)";
    }
  }
  return {};
}

}  // namespace gyrorig::core
