#pragma once
#include <stdexcept>
#include <string>

namespace gyrorig::sensors {

// A sensor or logger parameter out of its bounds. what() is one line, "PATH: what is wrong",
// with PATH the parameter's place in the `sensors:` section (board.gyro.axes.y.lpf.corner_Hz).
class SpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace gyrorig::sensors
