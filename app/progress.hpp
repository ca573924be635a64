#pragma once
#include <chrono>
#include <string>

namespace gyrorig::app {

// A one-line progress bar on stderr, shown only when stderr is a terminal and the work has
// taken more than a second, so pipes and CI logs stay clean.
class Progress {
 public:
  explicit Progress(std::string label);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Thread-safe enough for one writer; fraction in [0, 1]. Throws core::Interrupted after a
  // Ctrl-C or SIGTERM.
  void update(double fraction);
  void done();

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool tty_ = false;
  bool shown_ = false;
  int last_percent_ = -1;
};

}  // namespace gyrorig::app
