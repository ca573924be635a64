#include "gyrorig/core/error.hpp"

#include <utility>

namespace gyrorig::core {

std::string format_where(const Where& where, const std::string& message) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on chained string operator+.
  std::string out;
  if (!where.file.empty()) {
    out.append(where.file);
    if (where.line > 0) out.append(":").append(std::to_string(where.line));
    out.append(": ");
  }
  if (!where.key.empty()) out.append(where.key).append(": ");
  out.append(message);
  return out;
}

InputError::InputError(const std::string& message)
    : std::invalid_argument(message), message_(message) {}

InputError::InputError(Where where, const std::string& message)
    : std::invalid_argument(format_where(where, message)),
      where_(std::move(where)),
      message_(message) {}

InputError InputError::in_file(const std::string& file) const {
  Where w = where_;
  w.file = file;
  return InputError(std::move(w), message_);
}

}  // namespace gyrorig::core
