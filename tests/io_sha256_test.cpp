#include "gyrorig/io/sha256.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "support/run_gyrorig.hpp"

namespace gyrorig::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
const auto put = testing::write_text;

TEST(Sha256, MatchesTheStandardTestVectors) {
  // FIPS 180-2, appendix B.1 and the empty message.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const TempDir tmp("sha");
  std::string big(200000, 'a');  // more than one read block
  put(tmp.path() / "big", big);
  EXPECT_EQ(sha256_file(tmp.path() / "big"), sha256_hex(big));
  EXPECT_THROW(sha256_file(tmp.path() / "missing"), std::runtime_error);
}

}  // namespace
}  // namespace gyrorig::io
