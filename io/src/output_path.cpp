#include "gyrorig/io/output_path.hpp"

#include "gyrorig/core/error.hpp"

namespace gyrorig::io {

namespace fs = std::filesystem;

namespace {

const char* kind_of(fs::file_type t) {
  switch (t) {
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "of an unknown kind";
  }
}

}  // namespace

std::string replace_problem(const fs::path& path) {
  std::error_code ec;
  // symlink_status: a link is judged itself, not what it points to (renaming over it would
  // replace the link, and writing through it would write outside the output folder).
  const fs::file_status st = fs::symlink_status(path, ec);
  if (st.type() == fs::file_type::not_found || fs::is_regular_file(st)) return {};
  if (ec) return "cannot be examined: " + ec.message();
  return std::string("is ") + kind_of(st.type()) +
         ", not a regular file: gyrorig writes through a temporary file and a rename, which "
         "would replace it; give the path of a regular file or a new one";
}

void require_replaceable(const fs::path& path) {
  if (const std::string why = replace_problem(path); !why.empty()) {
    throw core::InputError(path.string() + ": " + why);
  }
}

}  // namespace gyrorig::io
