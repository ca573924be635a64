#include "gyrorig/core/version.hpp"

#include <gtest/gtest.h>

#include <string>

// The manifests and --version say the version project() gives: one number, checked here.
TEST(Version, IsTheProjectVersion) {
  EXPECT_EQ(std::string(gyrorig::core::kVersion), GYRORIG_PROJECT_VERSION);
}
