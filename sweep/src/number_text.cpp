#include "gyrorig/sweep/number_text.hpp"

#include <charconv>
#include <cmath>

namespace gyrorig::sweep {

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace gyrorig::sweep
