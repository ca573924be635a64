#pragma once
// The verdict against the datasheet.
#include <limits>
#include <string>

#include "gyrorig/core/outcomes.hpp"

#include "gyrorig/calib/estimate.hpp"
#include "gyrorig/calib/scale_estimate.hpp"

namespace gyrorig::calib {

// What the datasheet promises (never the as-built truth). NaN: not stated.
struct GyroDatasheet {
  std::string part;
  double nominal_scale_V_per_dps = std::numeric_limits<double>::quiet_NaN();
  double scale_tolerance_pct = std::numeric_limits<double>::quiet_NaN();
  double nominal_zero_rate_V = std::numeric_limits<double>::quiet_NaN();
  double full_scale_dps = std::numeric_limits<double>::quiet_NaN();
};

struct Verdict {
  ScaleMethod method = ScaleMethod::least_squares;     // whose scale factor was judged
  core::Polarity polarity = core::Polarity::kUnknown;  // against the datasheet's sign
  core::Verdict verdict = core::Verdict::kNoDatasheet;
  std::string reason;                                                     // one line a person reads
  double scale_deviation_pct = std::numeric_limits<double>::quiet_NaN();  // |Kc|/|nom| - 1
  double zero_bias_deviation_V = std::numeric_limits<double>::quiet_NaN();
  double zero_bias_deviation_dps = std::numeric_limits<double>::quiet_NaN();
};

// The magnitude |Kc| against |nominal| +- tolerance: in spec when the whole 95 % interval of
// |Kc| lies inside the band, out of spec when it lies wholly outside, inconclusive otherwise.
// Polarity is reported apart (an inverted output is a wiring or mounting fact, corrected by a
// sign). ZB is compared with the nominal zero-rate output and expressed in deg/s.
Verdict judge(const ScaleEstimate& scale_V_per_dps, const Estimate& zero_bias_V,
              const GyroDatasheet& sheet);

}  // namespace gyrorig::calib
