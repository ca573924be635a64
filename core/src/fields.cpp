#include "gyrorig/core/fields.hpp"

#include <charconv>
#include <sstream>

namespace gyrorig::core {

std::string format_number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string range_problem(double v, const Range& r) {
  if (std::isnan(v)) return "must be a finite number, got NaN";
  if (r.contains(v)) return {};
  std::ostringstream os;
  os << "value " << format_number(v) << " is out of range: must be ";
  if (r.min_exclusive && std::isinf(r.max)) {
    os << "greater than " << format_number(r.min);
  } else if (std::isinf(r.max)) {
    os << "at least " << format_number(r.min);
  } else if (std::isinf(r.min)) {
    os << "at most " << format_number(r.max);
  } else if (r.min_exclusive) {
    os << "greater than " << format_number(r.min) << " and at most " << format_number(r.max);
  } else {
    os << "between " << format_number(r.min) << " and " << format_number(r.max);
  }
  return os.str();
}

}  // namespace gyrorig::core
