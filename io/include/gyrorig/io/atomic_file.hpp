#pragma once
#include <filesystem>
#include <string_view>

namespace gyrorig::io {

// Writes `content` to `path` through a temporary file in the same directory and a rename,
// so an interrupted run never leaves a half-written file behind.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Writes every byte of `bytes` to the open descriptor `fd` with write(2), again after a
// signal or a short write: the journals' one frame or line per call. Throws
// std::runtime_error naming `path` (a full disk: ENOSPC, EFBIG).
void write_all(int fd, std::string_view bytes, const std::filesystem::path& path);

// Creates `dir` (and parents) if needed; throws InputError if it exists and is not a folder.
void ensure_directory(const std::filesystem::path& dir);

}  // namespace gyrorig::io
