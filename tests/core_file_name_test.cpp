// Names that become paths (core/src/file_name.cpp): plain names pass, every way out of the
// output folder is refused with a reason.
#include "gyrorig/core/file_name.hpp"

#include <gtest/gtest.h>

namespace gyrorig::core {
namespace {

TEST(PlainFileName, PlainNamesPass) {
  for (const char* ok : {"paper_idg300", "idg500_gyro_y", "a.b", "trial 7", "Kc-test", "é"}) {
    EXPECT_EQ(plain_file_name_problem(ok), "") << ok;
  }
}

TEST(PlainFileName, EveryWayOutIsRefused) {
  for (const char* bad :
       {"", ".", "..", "../../escape", "/etc", "a/b", "a\\b", "-rf", "tab\there", "new\nline"}) {
    EXPECT_NE(plain_file_name_problem(bad), "") << bad;
  }
  EXPECT_NE(plain_file_name_problem(std::string(129, 'x')), "");
  EXPECT_EQ(plain_file_name_problem(std::string(128, 'x')), "");
  EXPECT_NE(plain_file_name_problem(std::string("a\0b", 3)), "");
}

TEST(PortableFileName, OnlyCharactersNoShellReadsPass) {
  for (const char* ok : {"paper_idg300", "idg500-inverted", "a.b", "K2"}) {
    EXPECT_EQ(portable_file_name_problem(ok), "") << ok;
  }
  for (const char* bad : {"a;touch X;b", "a$(touch X)b", "a`id`b", "it's", "a\"b", "trial 7", "a*",
                          "~x", "é", ".hidden", "-rf", "", ".."}) {
    EXPECT_NE(portable_file_name_problem(bad), "") << bad;
  }
  EXPECT_TRUE(is_portable_path("/tmp/gyrorig-validate-Ab12Cd/case_1/seed_0"));
  for (const char* bad : {"", "/tmp/a b", "/tmp/it's", "/tmp/$HOME", "/tmp/a\"b"}) {
    EXPECT_FALSE(is_portable_path(bad)) << bad;
  }
}

}  // namespace
}  // namespace gyrorig::core
