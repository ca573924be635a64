#pragma once
// CRC-32 (zlib's polynomial, libdeflate's implementation): the check of each record of the
// journals a killed run resumes from (the dataset's record files, the sweep's case journal),
// so that a record garbled by a crash or changed by hand is found and made again. It finds
// accidents, not tampering: a crafted record passes it (the manifest's sha256 is the check of
// published files).
#include <cstdint>
#include <string>
#include <string_view>

namespace gyrorig::io {

std::uint32_t crc32(std::string_view bytes);

// The CRC as 8 lower-case hex digits, for text records.
std::string crc32_hex(std::string_view bytes);

}  // namespace gyrorig::io
