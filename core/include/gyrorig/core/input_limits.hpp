#pragma once
// The limits on what gyrorig reads, in one place so that docs/formats.md can quote them and
// every reader refuses the same input the same way: before reading, a file must be a regular
// file (not /dev/zero, a FIFO or a folder) no larger than its kind's limit, and while reading
// no line may be longer than kMaxLineBytes. A hostile or mistaken input is then refused in
// milliseconds instead of after seconds of parsing and gigabytes of memory.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace gyrorig::core {

// A scene, a mapping file, recording.json, camera.json: hand-written or written by gyrorig,
// a few kB each (the paper scene is 3 kB, recording.json 3 kB); 1 MiB leaves room for
// hundreds of dead weights or channels.
inline constexpr std::uintmax_t kMaxSmallFileBytes = std::uintmax_t{1} << 20;
// recording.csv, pot_static.csv, frames.csv: a 200 Hz logger with 10 columns of 15 characters
// writes about 110 MB an hour; 1 GiB is nine hours of it.
inline constexpr std::uintmax_t kMaxCsvFileBytes = std::uintmax_t{1} << 30;
// One CSV line: 10 columns need 160 bytes; 64 KiB allows 4000 columns of 16 characters.
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 16;
// Input text quoted in a message (a bad field, an unknown key) is cut to this many characters,
// so a 200 MB field is not echoed whole.
inline constexpr std::size_t kMaxEchoChars = 80;

// Empty if `file` is a regular file of at most max_bytes; otherwise why not ("is not a regular
// file", "is 2 GB, more than the 1 GiB limit of ...").
std::string input_file_problem(const std::filesystem::path& file, std::uintmax_t max_bytes);

// The whole file as text, after input_file_problem's checks. Throws InputError naming the
// file; what_to_do ends the message for a file that cannot be opened.
std::string read_input_file(const std::filesystem::path& file, std::uintmax_t max_bytes,
                            const std::string& what_to_do);

// `text` in single quotes, cut to kMaxEchoChars characters (whole UTF-8 sequences) and
// ended with "…" when it was longer.
std::string excerpt(std::string_view text);
// The same without the quotes, for text that a message shows bare ("--set KEY=VALUE: ...").
std::string cut(std::string_view text);

// Empty when `text` is valid UTF-8 (no overlong forms, surrogates or code points past
// U+10FFFF); otherwise where it is not ("byte 0xE9 at offset 4 is not UTF-8").
std::string utf8_problem(std::string_view text);

// What this process may hold in memory: the machine's physical memory, or less under
// `ulimit -v` (RLIMIT_AS) or `ulimit -d` (RLIMIT_DATA).
std::uint64_t memory_limit_bytes();

// Empty when `bytes`, what a task holds at once, fit in memory_limit_bytes(); otherwise "needs
// about 85.8 GiB at once, more than the 23.4 GiB this process may use (...)". Checked before
// the allocation, so a size that cannot be met is a message, not std::bad_alloc.
std::string memory_problem(std::uint64_t bytes);

// A byte count as "1 MiB", "1 GiB", "64 KiB" when exact, else bytes.
std::string format_bytes(std::uintmax_t bytes);

}  // namespace gyrorig::core
