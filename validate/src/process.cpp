#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/file_name.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/validate/external.hpp"

namespace gyrorig::validate {

namespace {

constexpr std::size_t kMaxStderrBytes = 64 * 1024;

// In the child, after fork: its own process group (so a time-out kills what the shell
// started too), stdin from /dev/null, stdout and stderr to the log, then the shell.
[[noreturn]] void exec_child(const std::string& command_line, const std::filesystem::path& log) {
  ::setpgid(0, 0);
  const int in = ::open("/dev/null", O_RDONLY);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0) ::_exit(126);
  ::dup2(in, 0);
  ::dup2(out, 1);
  ::dup2(out, 2);
  ::execl("/bin/sh", "sh", "-c", command_line.c_str(), static_cast<char*>(nullptr));
  ::_exit(127);
}

std::string head_of(const std::filesystem::path& log) {
  std::ifstream in(log, std::ios::binary);
  std::string s(kMaxStderrBytes, '\0');
  in.read(s.data(), static_cast<std::streamsize>(s.size()));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

}  // namespace

ProcessResult run_with_timeout(const std::string& command_line, double timeout_s,
                               const std::filesystem::path& log) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start the calibrator: fork failed");
  if (pid == 0) exec_child(command_line, log);
  ::setpgid(pid, pid);  // also here: the parent may kill before the child ran setpgid
  ProcessResult r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!r.timed_out) ::kill(-pid, SIGKILL);  // what the shell left running in the background
  if (WIFEXITED(status) && !r.timed_out) r.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.stderr_text = head_of(log);
  return r;
}

std::string command_for(const std::string& command, const std::filesystem::path& dir) {
  // Substituted bare: a path of portable characters means the same to the shell unquoted,
  // in '{dir}' and in "{dir}", so the user's quoting can neither break out nor add quotes.
  const std::string path = dir.string();
  if (!core::is_portable_path(path) || path.front() == '-') {
    throw core::InputError("the calibrator's folder " + core::excerpt(path) +
                           " holds a character other than A-Z a-z 0-9 . _ - /, which a shell "
                           "could read: it cannot be handed over as {dir}");
  }
  const std::string token = "{dir}";
  if (command.find(token) == std::string::npos) return command + " " + path;
  std::string out;
  std::size_t from = 0;
  for (auto at = command.find(token); at != std::string::npos; at = command.find(token, from)) {
    out += command.substr(from, at - from) + path;
    from = at + token.size();
  }
  return out + command.substr(from);
}

std::filesystem::path make_calibrator_work() {
  namespace fs = std::filesystem;
  // $TMPDIR when its path is absolute and portable (the folder is handed to a shell), else /tmp.
  std::error_code ec;
  fs::path base = fs::temp_directory_path(ec);
  if (ec || !base.is_absolute() || !core::is_portable_path(base.string())) base = "/tmp";
  // mkdtemp: a new folder only this process owns (a fixed name in a shared /tmp could be a
  // link another user planted), its six letters portable.
  std::string name = (base / "gyrorig-validate-XXXXXX").string();
  if (::mkdtemp(name.data()) == nullptr) {
    throw std::runtime_error("cannot make a folder for the calibrator's seeds in " + base.string() +
                             ": " + std::strerror(errno));
  }
  return name;
}

}  // namespace gyrorig::validate
