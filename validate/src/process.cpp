#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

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
  std::string quoted = "'";
  for (char c : dir.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  const std::string token = "{dir}";
  if (command.find(token) == std::string::npos) return command + " " + quoted;
  std::string out;
  std::size_t from = 0;
  for (auto at = command.find(token); at != std::string::npos; at = command.find(token, from)) {
    out += command.substr(from, at - from) + quoted;
    from = at + token.size();
  }
  return out + command.substr(from);
}

}  // namespace gyrorig::validate
