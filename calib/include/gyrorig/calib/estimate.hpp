#pragma once
#include <limits>
#include <string>

namespace gyrorig::calib {

// One calibrated number with its standard uncertainty and 95 % interval.
struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double std_error = std::numeric_limits<double>::quiet_NaN();
  double ci95_lo = std::numeric_limits<double>::quiet_NaN();
  double ci95_hi = std::numeric_limits<double>::quiet_NaN();
  std::string uncertainty;  // how std_error was obtained, e.g. "moving-block bootstrap"
  // Degrees of freedom behind std_error (infinite: known exactly); the interval is
  // value +- t95(dof) * std_error.
  double dof = std::numeric_limits<double>::infinity();
};

// value +- 1.96 * std_error.
Estimate normal_estimate(double value, double std_error, std::string uncertainty);
// value +- t95(dof) * std_error: for a standard error estimated from few independent pieces
// (a bootstrap over B blocks has about B - 1 degrees of freedom).
Estimate t_estimate(double value, double std_error, double dof, std::string uncertainty);

}  // namespace gyrorig::calib
