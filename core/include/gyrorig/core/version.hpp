#pragma once
// gyrorig's version, as project() in the top CMakeLists.txt gives it (a test checks the two
// agree); written into manifests so a folder says which gyrorig made it.
namespace gyrorig::core {

inline constexpr const char* kVersion = "0.1.0";

}  // namespace gyrorig::core
