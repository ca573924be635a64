#pragma once
// The one error for input gyrorig cannot use: a scene key out of range, a sensor parameter
// out of bounds, a recording the calibration cannot work with, a malformed file. It carries
// where the input came from (file, line, key path), so the command line prints one line and
// exits with status 2, and Python raises a ValueError naming the same place.
#include <stdexcept>
#include <string>

namespace gyrorig::core {

struct Where {
  std::string file;  // empty: not from a file (an option, a struct built in memory)
  int line = 0;      // 1-based; 0: no line
  std::string key;   // dotted key path, e.g. rig.bob.mass_kg; empty: none
};

// "FILE:LINE: KEY: message", each part left out when unknown.
std::string format_where(const Where& where, const std::string& message);

class InputError : public std::invalid_argument {
 public:
  // A message that already says what it needs to (an option, a computed condition).
  explicit InputError(const std::string& message);
  InputError(Where where, const std::string& message);

  const Where& where() const { return where_; }
  const std::string& message() const { return message_; }  // without the place

  // The same error read from `file` (for a library that did not know the file's name).
  InputError in_file(const std::string& file) const;

 private:
  Where where_;
  std::string message_;
};

}  // namespace gyrorig::core
