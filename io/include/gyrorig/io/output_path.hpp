#pragma once
// An output path that already exists and is not a regular file (a device, a FIFO, a socket,
// a folder or a symlink) belongs to the user: gyrorig writes through a temporary file and a
// rename, which would put a regular file in its place (`calibrate -o /dev/null`, or as root
// `validate --junit /dev/stdout`). Such a path is refused, never replaced.
#include <filesystem>
#include <string>

namespace gyrorig::io {

// Empty when `path` is absent or a regular file (not a symlink to one); otherwise why
// gyrorig will not replace it, e.g. "is a character device, not a regular file: ...".
std::string replace_problem(const std::filesystem::path& path);

// core::InputError "PATH: <replace_problem>" when replace_problem(path) is not empty.
void require_replaceable(const std::filesystem::path& path);

}  // namespace gyrorig::io
