#pragma once
// SHA-256 (OpenSSL's libcrypto) as lower-case hex: the identity of files in a manifest and of
// the inputs a run was made from.
#include <filesystem>
#include <string>
#include <string_view>

namespace gyrorig::io {

std::string sha256_hex(std::string_view bytes);

// The hash of a file's content, read in blocks; throws std::runtime_error if it cannot be read.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace gyrorig::io
