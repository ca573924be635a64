#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "gyrorig/core/interrupt.hpp"

namespace gyrorig::app {

Progress::Progress(std::string label)
    : label_(std::move(label)),
      start_(std::chrono::steady_clock::now()),
      tty_(::isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() { done(); }

void Progress::update(double fraction) {
  // Every long stage reports progress: its reports are where a Ctrl-C stops it.
  core::throw_if_interrupted();
  if (!tty_) return;
  const auto elapsed = std::chrono::steady_clock::now() - start_;
  if (!shown_ && elapsed < std::chrono::seconds(1)) return;
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  shown_ = true;
  constexpr int kWidth = 30;
  const int filled = percent * kWidth / 100;
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label_.c_str(), filled,
               "##############################", kWidth - filled, "", percent);
  std::fflush(stderr);
}

void Progress::done() {
  if (shown_) {
    std::fprintf(stderr, "\r%s done%*s\n", label_.c_str(), 40, "");
    shown_ = false;
  }
}

}  // namespace gyrorig::app
