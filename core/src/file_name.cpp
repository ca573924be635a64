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

namespace {

bool portable(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

}  // namespace

std::string portable_file_name_problem(std::string_view name) {
  if (std::string why = plain_file_name_problem(name); !why.empty()) return why;
  if (name.front() == '.') return "must not start with '.' (it names a file or folder)";
  for (const char c : name) {
    if (!portable(c)) {
      return "must hold only the characters A-Z a-z 0-9 . _ - (it names a folder that is "
             "handed to a shell command)";
    }
  }
  return {};
}

bool is_portable_path(std::string_view path) {
  for (const char c : path) {
    if (!portable(c) && c != '/') return false;
  }
  return !path.empty();
}

}  // namespace gyrorig::core
