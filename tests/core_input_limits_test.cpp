// The input limits (core/input_limits.hpp, issue 9): a file must be a regular file within its
// kind's size limit before it is read, and echoed input text is cut short.
#include "gyrorig/core/input_limits.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "gyrorig/core/error.hpp"

namespace gyrorig::core {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() /
         ("gyrorig_core_limits_" + std::to_string(::getpid()) + "_" + name);
}

std::string error_of(const fs::path& file, std::uintmax_t max_bytes) {
  try {
    read_input_file(file, max_bytes, "give another");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(InputLimits, DevicesFifosAndFoldersAreRefusedBeforeReading) {
  // /dev/zero would be read for ever (calibrate --recording /dev/zero never ended).
  EXPECT_EQ(error_of("/dev/zero", kMaxSmallFileBytes),
            "/dev/zero: is not a regular file (a device, FIFO or socket); give another");
  const fs::path fifo = scratch("fifo");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(error_of(fifo, kMaxSmallFileBytes).find("is not a regular file"), std::string::npos);
  fs::remove(fifo);
  EXPECT_NE(error_of(fs::temp_directory_path(), kMaxSmallFileBytes).find("is a folder"),
            std::string::npos);
  EXPECT_NE(error_of(scratch("missing"), kMaxSmallFileBytes).find("not found"), std::string::npos);
}

TEST(InputLimits, AFileOverItsLimitIsRefusedByItsSize) {
  const fs::path f = scratch("big");
  std::ofstream(f) << "x";
  fs::resize_file(f, kMaxSmallFileBytes + 1);  // sparse: no disk used
  EXPECT_EQ(error_of(f, kMaxSmallFileBytes),
            f.string() +
                ": is 1048577 bytes, more than the limit of 1 MiB for this kind of file "
                "(docs/formats.md, Limits); give another");
  fs::resize_file(f, kMaxSmallFileBytes);
  EXPECT_EQ(read_input_file(f, kMaxSmallFileBytes, "").size(), kMaxSmallFileBytes);
  fs::remove(f);
}

// 'text' (appended: GCC 12 warns falsely, -Wrestrict, on chained string operator+).
std::string in_quotes(const std::string& text, const char* tail = "") {
  return std::string("'").append(text).append(tail).append("'");
}

TEST(InputLimits, EchoedTextIsCutAtWholeCharacters) {
  EXPECT_EQ(excerpt("abc"), "'abc'");
  EXPECT_EQ(excerpt(std::string(kMaxEchoChars, 'x')), in_quotes(std::string(kMaxEchoChars, 'x')));
  EXPECT_EQ(excerpt(std::string(200'000, 'x')), in_quotes(std::string(kMaxEchoChars, 'x'), "…"));
  // 81 two-byte characters: 80 of them kept whole, none split.
  std::string umlauts;
  for (std::size_t i = 0; i <= kMaxEchoChars; ++i) umlauts += "ü";
  EXPECT_EQ(excerpt(umlauts), in_quotes(umlauts.substr(0, 2 * kMaxEchoChars), "…"));
  EXPECT_EQ(format_bytes(kMaxCsvFileBytes), "1 GiB");
  EXPECT_EQ(format_bytes(kMaxLineBytes), "64 KiB");
  EXPECT_EQ(format_bytes(1000), "1000 bytes");
}

TEST(InputLimits, Utf8IsCheckedByTheRfc3629Rules) {
  EXPECT_EQ(utf8_problem("plain ascii"), "");
  EXPECT_EQ(utf8_problem("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"), "");       // é € 😀
  EXPECT_EQ(utf8_problem("caf\xE9"), "byte 0xE9 at offset 3 is not UTF-8");       // Latin-1
  EXPECT_EQ(utf8_problem("\xC0\xAF"), "byte 0xC0 at offset 0 is not UTF-8");      // overlong '/'
  EXPECT_EQ(utf8_problem("\xED\xA0\x80"), "byte 0xED at offset 0 is not UTF-8");  // surrogate
  EXPECT_EQ(utf8_problem("\xF4\x90\x80\x80"), "byte 0xF4 at offset 0 is not UTF-8");  // > U+10FFFF
  EXPECT_EQ(utf8_problem("ab\xE2\x82"), "byte 0xE2 at offset 2 is not UTF-8");        // cut short
}

}  // namespace
}  // namespace gyrorig::core
