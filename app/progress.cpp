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

Progress::Progress(std::string label, std::size_t total) : Progress(std::move(label)) {
  total_ = total;
}

Progress::~Progress() { done(); }

void Progress::items_done(std::size_t n) {
  core::throw_if_interrupted();
  if (total_ == 0) return;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed_s > 0.0 ? static_cast<double>(n) / elapsed_s : 0.0;
  const double left_s = rate > 0.0 ? static_cast<double>(total_ - n) / rate : 0.0;
  const double fraction = static_cast<double>(n) / static_cast<double>(total_);
  if (tty_) {
    if (!shown_ && elapsed_s < 1.0) return;
    const int percent = static_cast<int>(fraction * 100.0);
    if (percent == last_percent_ && n != total_) return;
    last_percent_ = percent;
    shown_ = true;
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu, %.1f/s, %.0f s left ", label_.c_str(), filled,
                 "##############################", kWidth - filled, "", n, total_, rate, left_s);
    std::fflush(stderr);
    return;
  }
  const int tenth = static_cast<int>(fraction * 10.0);
  if (tenth <= last_tenth_ || elapsed_s < 1.0) return;
  last_tenth_ = tenth;
  std::fprintf(stderr, "%s: %zu/%zu (%d %%), %.1f/s, %.0f s left\n", label_.c_str(), n, total_,
               tenth * 10, rate, left_s);
}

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
