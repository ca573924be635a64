// The one input error (core/src/error.cpp): what it prints is FILE:LINE: KEY: message, with
// the parts it does not know left out, and it keeps the parts apart for callers.
#include "gyrorig/core/error.hpp"

#include <gtest/gtest.h>

namespace gyrorig::core {
namespace {

TEST(InputError, PrintsEveryPartItKnows) {
  EXPECT_STREQ(InputError({"a.yaml", 7, "rig.bob.mass_kg"}, "must be > 0").what(),
               "a.yaml:7: rig.bob.mass_kg: must be > 0");
  EXPECT_STREQ(InputError({"a.yaml", 0, "seed"}, "bad").what(), "a.yaml: seed: bad");
  EXPECT_STREQ(InputError({"", 0, "board.gyro.axes.y.lpf.corner_Hz"}, "must be > 0").what(),
               "board.gyro.axes.y.lpf.corner_Hz: must be > 0");
  EXPECT_STREQ(InputError("no rest period").what(), "no rest period");
}

TEST(InputError, KeepsThePartsAndTakesAFileLater) {
  const InputError e({"", 0, "release_t_s"}, "before the first sample");
  EXPECT_EQ(e.where().key, "release_t_s");
  EXPECT_EQ(e.message(), "before the first sample");
  const InputError f = e.in_file("run/recording.json");
  EXPECT_STREQ(f.what(), "run/recording.json: release_t_s: before the first sample");
  EXPECT_EQ(f.where().file, "run/recording.json");
}

// A ValueError in Python, an invalid_argument in C++: callers catch bad input as one type.
TEST(InputError, IsAnInvalidArgument) {
  EXPECT_THROW(throw InputError("x"), std::invalid_argument);
}

}  // namespace
}  // namespace gyrorig::core
