#include "gyrorig/calib/scale_estimate.hpp"

namespace gyrorig::calib {

const char* scale_method_name(ScaleMethod method) {
  switch (method) {
    case ScaleMethod::histogram_mode:
      return "histogram_mode";
    case ScaleMethod::least_squares:
      return "least_squares";
    case ScaleMethod::total_least_squares:
      return "total_least_squares";
    case ScaleMethod::integrated:
      return "integrated";
    case ScaleMethod::anharmonic:
      return "anharmonic";
  }
  return "unknown";
}

ScaleEstimate scale_estimate(ScaleMethod method, const Estimate& kc_V_per_dps) {
  ScaleEstimate e;
  static_cast<Estimate&>(e) = kc_V_per_dps;
  e.method = method;
  return e;
}

}  // namespace gyrorig::calib
