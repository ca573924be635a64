#include "gyrorig/io/input_domains.hpp"

#include <cmath>

namespace gyrorig::io {

std::string domain_problem(double v, const Domain& d) {
  std::string why = core::range_problem(v, d.range);
  if (why.empty() && d.non_zero && v == 0.0) why = "must not be 0";
  if (why.empty() && d.whole && v != std::floor(v)) {
    why = "must be a whole number, got " + core::format_number(v);
  }
  if (why.empty()) return why;
  return why.append(" (").append(d.why).append(")");
}

double checked(double v, const Domain& d, const core::Where& where) {
  if (const std::string why = domain_problem(v, d); !why.empty()) {
    throw core::InputError(where, why);
  }
  return v;
}

}  // namespace gyrorig::io
