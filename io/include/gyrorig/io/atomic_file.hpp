#pragma once
#include <filesystem>
#include <string_view>

namespace gyrorig::io {

// Writes `content` to `path` through a temporary file in the same directory and a rename,
// so an interrupted run never leaves a half-written file behind.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Creates `dir` (and parents) if needed; throws InputError if it exists and is not a folder.
void ensure_directory(const std::filesystem::path& dir);

}  // namespace gyrorig::io
