// `gyrorig run` on the paper scenes writes the recorded bytes (tests/data/
// run_paper_sha256_5a5247c.txt): every file, the same name, the same hash. A change that
// moves them on purpose regenerates the file with the command below and says why in its header.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "gyrorig/io/manifest.hpp"
#include "gyrorig/io/sha256.hpp"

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

// path -> sha256, as sha256sum prints them.
std::map<std::string, std::string> hashes(std::istream& in) {
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto gap = line.find("  ");
    std::string path = line.substr(gap + 2);
    const auto note = path.find(" (");
    if (note != std::string::npos) path.resize(note);
    out[path] = line.substr(0, gap);
  }
  return out;
}

TEST(RunBytes, PaperScenesWriteTheRecordedBytes) {
  const fs::path dir =
      fs::temp_directory_path() / ("gyrorig_run_bytes_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string out = dir.string();
  const char* argv[] = {"gyrorig", "run", "--out", out.c_str()};
  ASSERT_EQ(run_cli(4, argv), 0);
  // truth.json names the scene file by its absolute path: hashed without that line.
  std::istringstream now(command_output(
      "cd '" + out +
      "' && find . -type f ! -name truth.json ! -name manifest.json | sort | xargs sha256sum && "
      "for f in $(find . -name truth.json | sort); do "
      "printf '%s  %s\\n' \"$(grep -v '\"scene_file\"' $f | sha256sum | cut -d' ' "
      "-f1)\" $f; done"));
  std::ifstream before(fs::path(GYRORIG_TEST_DATA_DIR) / "run_paper_sha256_5a5247c.txt");
  const auto expected = hashes(before), got = hashes(now);
  ASSERT_EQ(expected.size(), 71u);
  for (const auto& [path, hash] : expected) {
    ASSERT_TRUE(got.count(path)) << path << " was not written";
    EXPECT_EQ(got.at(path), hash) << path;
  }
  for (const auto& [path, hash] : got) EXPECT_TRUE(expected.count(path)) << path << " is new";
  // manifest.json came later (issue 9): it lists exactly those files with their real hashes
  // (its truth.json hashes carry the checkout's path, so it is not in the recorded list).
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

}  // namespace
}  // namespace gyrorig::app
