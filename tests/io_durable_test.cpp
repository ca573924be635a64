// Durability (issue 19): every published file's data is synced before the rename that gives
// it its name, and its folder after, so a power cut never leaves a manifest listing a file
// that did not reach the disk. The syncs are observed through io::observe_syncs, with what
// was on disk under each name at the moment of each sync.
#include "gyrorig/io/durable.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

struct Sync {
  fs::path path;
  bool manifest_existed;  // manifest.json in the output folder when the sync ran
};

// Records every sync while alive.
struct Observed {
  std::vector<Sync> syncs;
  fs::path manifest;
  explicit Observed(fs::path manifest_path) : manifest(std::move(manifest_path)) {
    observe_syncs([this](const fs::path& p) { syncs.push_back({p, fs::exists(manifest)}); });
  }
  ~Observed() { observe_syncs({}); }
  std::ptrdiff_t index_of(const fs::path& p) const {
    const auto it =
        std::find_if(syncs.begin(), syncs.end(), [&](const Sync& s) { return s.path == p; });
    return it == syncs.end() ? -1 : it - syncs.begin();
  }
};

TEST(Durable, AnAtomicWriteSyncsTheDataBeforeTheRenameAndTheFolderAfter) {
  const TempDir tmp("durable_atomic");
  const fs::path file = tmp.path() / "a.json";
  Observed seen(tmp.path() / "unused");
  write_file_atomic(file, "{}\n");
  ASSERT_EQ(seen.syncs.size(), 2u);
  EXPECT_EQ(seen.syncs[0].path.parent_path(), tmp.path());
  EXPECT_EQ(seen.syncs[0].path.filename().string().rfind("a.json.tmp.", 0), 0u)
      << seen.syncs[0].path;
  EXPECT_EQ(seen.syncs[1].path, tmp.path());
}

TEST(Durable, APublishSyncsEveryFileThenTheirFoldersThenTheManifest) {
  const TempDir tmp("durable_publish");
  const fs::path dir = tmp.path() / "new" / "out";
  Observed seen(dir / kManifestJson);
  {
    OutputFolder out(dir, "simulate");
    // Written into staging: not synced one by one, but once at publish.
    write_file_atomic(out.staging() / "a.csv", "x\n");
    fs::create_directories(out.staging() / "sub" / "deeper");
    write_file_atomic(out.staging() / "sub" / "deeper" / "b.csv", "y\n");
    EXPECT_TRUE(seen.syncs.empty());
    const fs::path staging = out.staging();
    out.publish();
    for (const char* f : {"a.csv", "sub/deeper/b.csv"}) {
      const auto at = seen.index_of(staging / f);
      EXPECT_GE(at, 0) << f << ": its data was not synced before its rename";
    }
  }
  // Each folder a file was renamed into, after the renames and before the manifest exists.
  for (const fs::path& folder : {dir, dir / "sub", dir / "sub" / "deeper"}) {
    const auto at = seen.index_of(folder);
    ASSERT_GE(at, 0) << folder;
    EXPECT_FALSE(seen.syncs[static_cast<std::size_t>(at)].manifest_existed) << folder;
  }
  // The manifest's own data before its rename, then its folder once it is there; and the
  // parents of the two folders the run created.
  const auto manifest_data = std::find_if(seen.syncs.begin(), seen.syncs.end(), [&](const Sync& s) {
    return s.path.filename().string().rfind("manifest.json.tmp.", 0) == 0;
  });
  ASSERT_NE(manifest_data, seen.syncs.end());
  EXPECT_FALSE(manifest_data->manifest_existed);
  EXPECT_TRUE(seen.syncs.back().manifest_existed);
  EXPECT_GE(seen.index_of(tmp.path()), 0);
  EXPECT_GE(seen.index_of(tmp.path() / "new"), 0);
}

TEST(Durable, OnlyAPathInAStagingFolderCountsAsStaged) {
  EXPECT_TRUE(in_staging_folder("/x/.gyrorig-staging-12/a.csv"));
  EXPECT_TRUE(in_staging_folder("out/.gyrorig-staging-12/frames/f.png"));
  EXPECT_FALSE(in_staging_folder("out/a.csv"));
  EXPECT_FALSE(in_staging_folder("out/.gyrorig-staging-12"));  // the folder itself is not in it
  EXPECT_FALSE(in_staging_folder("staging/a.csv"));
}

}  // namespace
}  // namespace gyrorig::io
