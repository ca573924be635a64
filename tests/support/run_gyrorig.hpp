#pragma once
// Runs the gyrorig binary as a user would and captures what it says.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gyrorig::testing {

struct CommandResult {
  int status = -1;  // exit status
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes `text` to `p`, making its folder first.
inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// `args` is appended to the binary's path as shell words (quote them yourself if needed).
// `shell_prefix` runs before it in the same shell (e.g. "ulimit -f 100;"); the binary is
// exec'd, so the exit status is its own.
inline CommandResult run_gyrorig(const std::string& args, const std::string& shell_prefix = "") {
  static int counter = 0;
  const auto err_file =
      std::filesystem::temp_directory_path() /
      ("gyrorig_stderr_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string cmd = "{ " + shell_prefix + " exec " + std::string(GYRORIG_BINARY) + " " +
                          args + "; } 2>" + err_file.string() + " </dev/null";
  CommandResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int raw = ::pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.err = read_text(err_file);
  std::filesystem::remove(err_file);
  return r;
}

// A fresh, empty folder under the system temp dir, removed when the object goes.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("gyrorig_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace gyrorig::testing
