// `gyrorig run` on the paper scenes writes what docs/reliability.md promises on any x86-64
// machine (tests/support/run_paper_promise.hpp): the recorded bytes of every file but the
// truth trace and the frames, which are compared by value. Run here, and run again as an older
// CPU (qemu-x86_64 -cpu Nehalem: no AVX, no FMA, a 32 KiB L1 data cache), which is how a
// calibration.json that followed Eigen's cache-size blocking was found. A change that moves the
// outputs on purpose regenerates tests/data/run_paper_sha256_5a5247c.txt and tests/data/run_paper/
// (docs/reliability.md says how) and says why in the hash file's header.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "gyrorig/io/manifest.hpp"
#include "gyrorig/io/sha256.hpp"
#include "support/run_paper_promise.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;

std::string command_output(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  ::pclose(p);
  return out;
}

// path -> sha256 of every file the run wrote but manifest.json; truth.json names the scene file
// by its absolute path, so it is hashed without that line.
std::map<std::string, std::string> hashes_of_run(const fs::path& dir) {
  std::istringstream now(command_output(
      "cd '" + dir.string() +
      "' && find . -type f ! -name truth.json ! -name manifest.json | sort | xargs sha256sum && "
      "for f in $(find . -name truth.json | sort); do "
      "printf '%s  %s\\n' \"$(grep -v '\"scene_file\"' $f | sha256sum | cut -d' ' "
      "-f1)\" $f; done"));
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(now, line)) {
    const auto gap = line.find("  ");
    if (gap != std::string::npos) out[line.substr(gap + 2)] = line.substr(0, gap);
  }
  return out;
}

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / (tag + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(RunBytes, PaperScenesWriteThePromisedOutputs) {
  const fs::path dir = fresh_dir("gyrorig_run_bytes_");
  const std::string out = dir.string();
  const char* argv[] = {"gyrorig", "run", "--out", out.c_str()};
  ASSERT_EQ(run_cli(4, argv), 0);
  test::expect_run_paper_promise(dir, hashes_of_run(dir));
  // manifest.json came later (issue 9): it lists exactly those files with their real hashes
  // (its truth.json hashes carry the checkout's path, so it is not in the recorded list).
  const auto expected = test::recorded_run_paper();
  const auto manifest = io::read_manifest(dir);
  ASSERT_TRUE(manifest.has_value());
  ASSERT_EQ(manifest->runs.size(), 1u);
  ASSERT_EQ(manifest->runs[0].files.size(), expected.size());
  for (const auto& f : manifest->runs[0].files) {
    ASSERT_TRUE(expected.count("./" + f.path)) << f.path;
    EXPECT_EQ(f.sha256, io::sha256_file(dir / f.path)) << f.path;
  }
  fs::remove_all(dir);
}

// The same binary as a CPU without AVX or FMA and with other cache sizes (about a minute:
// the frames are drawn under emulation). scripts/setup.sh installs qemu-user.
TEST(RunBytes, AnOlderCpuWritesThePromisedOutputsToo) {
  ASSERT_EQ(std::system("command -v qemu-x86_64 >/dev/null"), 0)
      << "qemu-x86_64 is missing: run scripts/setup.sh (Debian's qemu-user)";
  const fs::path dir = fresh_dir("gyrorig_run_nehalem_");
  const std::string cmd = "qemu-x86_64 -cpu Nehalem '" + std::string(GYRORIG_BINARY) +
                          "' run --out '" + dir.string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  test::expect_run_paper_promise(dir, hashes_of_run(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gyrorig::app
