// manifest.json read back as hostile input: nothing it lists may lie outside its folder.
#include "gyrorig/io/manifest.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/sha256.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
const auto put = testing::write_text;

TEST(Manifest, AHostileManifestCannotPointOutsideItsFolder) {
  const TempDir tmp("of_hostile");
  const std::string entry = R"({"bytes": 1, "sha256": ")" + sha256_hex("x") + R"(", "path": ")";
  for (const char* path : {"../escape", "/etc/passwd", "a/../../b", "", "a//b"}) {
    put(tmp.path() / kManifestJson,
        R"({"format": "gyrorig-manifest/1", "gyrorig_version": "0", "runs": [{"command": "s",
        "files": [)" +
            entry + path + R"("}]}]})");
    EXPECT_THROW(read_manifest(tmp.path()), core::InputError) << path;
  }
  put(tmp.path() / kManifestJson, R"({"format": "something-else/1", "runs": []})");
  EXPECT_THROW(read_manifest(tmp.path()), core::InputError);
  put(tmp.path() / kManifestJson, "{");
  EXPECT_THROW(read_manifest(tmp.path()), core::InputError);
}

TEST(Manifest, AnInterruptedPublishIsRefusedByReaders) {
  const TempDir tmp("of_marker");
  EXPECT_NO_THROW(require_complete_folder(tmp.path(), "DIR"));
  put(tmp.path() / kPublishingMarker, "simulate\n");
  EXPECT_TRUE(publish_interrupted(tmp.path()));
  EXPECT_THROW(require_complete_folder(tmp.path(), "DIR"), core::InputError);
}

}  // namespace
}  // namespace gyrorig::io
