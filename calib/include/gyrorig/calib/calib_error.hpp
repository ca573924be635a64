#pragma once
#include <stdexcept>

namespace gyrorig::calib {

// Input the calibration cannot work with (no rest period, a swing too small, a constant
// signal...). The message says what is wrong and what to do; the caller adds the file name.
class CalibError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gyrorig::calib
