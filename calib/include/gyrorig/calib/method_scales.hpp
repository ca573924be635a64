#pragma once
// The methods' Kc of one gyro by name, in calibration.json's order: the one list every place
// that maps a method's name to its estimate reads (the comparison with the truth, a lab's
// calibration.json read back, the sweep's columns, Python's `methods`), so that a method added
// here reaches all of them and none can name a field another does not.
#include <array>
#include <string_view>
#include <utility>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::calib {

inline constexpr std::array<const char*, 5> kScaleMethods = {
    "histogram_mode", "least_squares", "total_least_squares", "integrated", "anharmonic"};

// (name, &estimate) for each of kScaleMethods, in its order; Gyro is GyroCalibration or
// const GyroCalibration, and the pointers are into g.
template <class Gyro>
auto method_scales(Gyro& g) {
  using Ptr = decltype(&g.least_squares);
  return std::array<std::pair<const char*, Ptr>, kScaleMethods.size()>{{
      {kScaleMethods[0], &g.histogram_mode},
      {kScaleMethods[1], &g.least_squares},
      {kScaleMethods[2], &g.total_least_squares},
      {kScaleMethods[3], &g.integrated},
      {kScaleMethods[4], &g.anharmonic},
  }};
}

// The estimate of the method called `name`; nullptr for a name that is none of them.
template <class Gyro>
auto method_scale(Gyro& g, std::string_view name) -> decltype(&g.least_squares) {
  for (const auto& [method, estimate] : method_scales(g)) {
    if (name == method) return estimate;
  }
  return nullptr;
}

}  // namespace gyrorig::calib
