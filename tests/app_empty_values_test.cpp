// Empty, null and out-of-range command-line values are refused with exit status 2, never
// read as the default (issue 9): --seed '' / -1 / 2^63, --set KEY= and KEY=~.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/run_gyrorig.hpp"

namespace gyrorig {
namespace {

using testing::run_gyrorig;
using testing::TempDir;

TEST(EmptyValues, SeedsMustBeWholeNumbersInRange) {
  const TempDir dir("empty_seed");
  const std::string out = " --out " + (dir.path() / "x").string();
  for (const char* seed : {"''", "-1", "9223372036854775808", "1e3"}) {
    for (const char* cmd : {"simulate --no-figures", "run --no-frames --no-figures"}) {
      const auto r = run_gyrorig(std::string(cmd) + " --seed " + seed + out);
      EXPECT_EQ(r.status, 2) << cmd << " --seed " << seed;
      EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x"));
}

TEST(EmptyValues, AnEmptySetValueIsRefusedByItsKey) {
  const TempDir dir("empty_set");
  for (const char* set : {"sensors.opamp.gain=", "rig.bob.mass_kg=~"}) {
    const auto r = run_gyrorig(std::string("simulate --no-figures --set '") + set + "' --out " +
                               (dir.path() / "x").string());
    EXPECT_EQ(r.status, 2) << set;
    EXPECT_NE(r.err.find("is empty: give a value"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x"));
}

}  // namespace
}  // namespace gyrorig
