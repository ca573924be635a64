// gyrorig sweep's options as a user mistypes them: options that cannot go together, a value out
// of range said as typed with the range that holds, a repeated --set, and a merge after the
// sweep file changed. Each is exit status 2 with nothing written.
#include <gtest/gtest.h>

#include <filesystem>

#include "sweep_fixtures.hpp"

namespace gyrorig {
namespace {

namespace fs = std::filesystem;
using testing::run_gyrorig;
using testing::TempDir;

struct Refusal {
  std::string args;     // after "sweep FILE"
  std::string message;  // what stderr must hold
};

void expect_refused(const TempDir& dir, const std::string& file, const Refusal& r) {
  const auto out = dir.path() / "out";
  const auto res = run_gyrorig("sweep " + file + " " + r.args + " --out " + out.string());
  EXPECT_EQ(res.status, 2) << r.args << "\n" << res.err;
  EXPECT_NE(res.err.find(r.message), std::string::npos) << r.args << "\n" << res.err;
  EXPECT_FALSE(fs::exists(out)) << r.args;
}

TEST(SweepOptions, ConflictingOptionsAreRefused) {
  const TempDir dir("sweep_opts");
  const std::string file = testing::write_sweep(dir, testing::kSmallSweep);
  const std::vector<Refusal> refusals = {
      {"--case 1 --shard 1/2", "--case 1 runs one case alone: --shard cannot go with it"},
      {"--case 0 --resume", "--case 0 runs one case alone: --resume cannot go with it"},
      {"--case 0 --retry-failed", "--case 0 runs one case alone: --retry-failed cannot go"},
      {"--case 0 --mpi", "--case 0 runs one case alone: --mpi cannot go with it"},
  };
  for (const auto& r : refusals) expect_refused(dir, file, r);
  const auto m = dir.path() / "m";
  const auto res = run_gyrorig("sweep --shard 1/2 merge " + dir.str() + " --out " + m.string());
  EXPECT_EQ(res.status, 2) << res.err;
  EXPECT_NE(res.err.find("gyrorig sweep merge: --shard is an option of a sweep run"),
            std::string::npos)
      << res.err;
  EXPECT_FALSE(fs::exists(m));
}

TEST(SweepOptions, AValueOutOfRangeIsSaidAsTypedWithTheRange) {
  const TempDir dir("sweep_opts");
  const std::string file = testing::write_sweep(dir, testing::kSmallSweep);
  const std::vector<Refusal> refusals = {
      {"--case -1", "--case -1: the sweep has 4 cases (0 ... 3)"},
      {"--case 18446744073709551616", "--case 18446744073709551616: the sweep has 4 cases"},
      {"--case 1.5", "--case 1.5: the sweep has 4 cases (0 ... 3)"},
      {"--max-cases 0", "'0' is not a whole number from 1 to 18446744073709551615"},
      {"--max-cases -1", "'-1' is not a whole number from 1 to 18446744073709551615"},
      {"--threads 2000", "'2000' is not a whole number from 0 to 1024"},
      {"--threads 1e2", "'1e2' is not a whole number from 0 to 1024"},
  };
  for (const auto& r : refusals) expect_refused(dir, file, r);
}

TEST(SweepOptions, ASceneKeySetTwiceIsRefused) {
  const TempDir dir("sweep_opts");
  const auto out = dir.path() / "out";
  const auto r =
      run_gyrorig("simulate " + testing::paper_scene() +
                  " --set rig.bob.mass_kg=0.4 --set rig.bob.mass_kg=0.5 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--set rig.bob.mass_kg=0.5: rig.bob.mass_kg is already set by --set "
                       "rig.bob.mass_kg=0.4; give each key once"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SweepOptions, MergeAfterTheSweepFileChangedSaysSo) {
  const TempDir dir("sweep_opts");
  const std::string file = testing::write_sweep(dir, testing::kSmallSweep);
  const auto s1 = dir.path() / "s1", s2 = dir.path() / "s2", m = dir.path() / "m";
  for (const auto& [k, d] : {std::pair{"1/2", s1}, std::pair{"2/2", s2}}) {
    const auto r = run_gyrorig("sweep " + file + " --shard " + k + " --out " + d.string());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  testing::write_sweep(dir,
                       std::string(testing::kSmallSweep) + "  trial.release_deg: [-30, -40]\n");
  const auto r =
      run_gyrorig("sweep merge " + s1.string() + " " + s2.string() + " --out " + m.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(file + ": 8 cases, where it had 4 when its shards ran: the sweep file or "
                              "its base scene changed since the shards were made"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("--max-cases"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(m));
}

}  // namespace
}  // namespace gyrorig
