#pragma once
// Numbers and time windows as the core::InputError messages print them.
#include <cstdio>
#include <string>

#include "gyrorig/calib/zero_bias.hpp"

namespace gyrorig::calib {

inline std::string num(double v, const char* f = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

inline std::string window_text(const TimeWindow& w) {
  return num(w.start_s, "%.3f") + "-" + num(w.end_s, "%.3f") + " s";
}

}  // namespace gyrorig::calib
