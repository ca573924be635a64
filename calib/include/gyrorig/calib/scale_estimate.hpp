#pragma once
// The scale factor Kc as one method estimated it, so a verdict or a report can say which
// method its number came from.
#include "gyrorig/calib/estimate.hpp"

namespace gyrorig::calib {

enum class ScaleMethod {
  histogram_mode,
  least_squares,
  total_least_squares,
  integrated,
  anharmonic
};

// The key the calibration file files the method under, e.g. "least_squares".
const char* scale_method_name(ScaleMethod method);

// Derived from Estimate so that code reading a scale factor's value and interval reads it
// as before.
struct ScaleEstimate : Estimate {
  ScaleMethod method = ScaleMethod::least_squares;
};

ScaleEstimate scale_estimate(ScaleMethod method, const Estimate& kc_V_per_dps);

}  // namespace gyrorig::calib
