#pragma once
#include <chrono>
#include <cstddef>
#include <string>

namespace gyrorig::app {

// A one-line progress bar on stderr, shown only when stderr is a terminal and the work has
// taken more than a second, so pipes and CI logs stay clean. Counting items (a sweep's
// cases), it also shows their count, rate and the time left, and off a terminal prints a
// plain line at each tenth instead.
class Progress {
 public:
  explicit Progress(std::string label);
  Progress(std::string label, std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Thread-safe enough for one writer; fraction in [0, 1]. Throws core::Interrupted after a
  // Ctrl-C or SIGTERM.
  void update(double fraction);
  void items_done(std::size_t done);  // with a total: one writer
  void done();

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool tty_ = false;
  bool shown_ = false;
  int last_percent_ = -1;
  std::size_t total_ = 0;
  int last_tenth_ = 0;
};

}  // namespace gyrorig::app
