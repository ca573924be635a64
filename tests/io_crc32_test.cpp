// The record check of the resume journals: zlib's CRC-32, so a record written by one build is
// read by any other.
#include "gyrorig/io/crc32.hpp"

#include <gtest/gtest.h>

namespace gyrorig::io {
namespace {

TEST(Crc32, IsZlibsCrc32) {
  // The check value of the CRC-32/ISO-HDLC catalogue entry.
  EXPECT_EQ(crc32("123456789"), 0xcbf43926u);
  EXPECT_EQ(crc32(""), 0u);
  EXPECT_EQ(crc32_hex("123456789"), "cbf43926");
  EXPECT_EQ(crc32_hex("a"), "e8b7be43");  // leading digits kept as written: 8 of them
}

TEST(Crc32, ChangesWithAnyOneDigit) {
  const std::string record = R"({"case":3,"zeta":0.0123})";
  std::string changed = record;
  changed[changed.size() - 3] = '4';
  EXPECT_NE(crc32(record), crc32(changed));
}

}  // namespace
}  // namespace gyrorig::io
