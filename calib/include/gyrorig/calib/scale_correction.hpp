#pragma once
// A multiplicative correction to every scale factor, with its uncertainty: the output
// filter's gain (output_filter.hpp) and the zero-rate slope under a cubic nonlinearity
// (zero_rate_scale.hpp) are both of this form.
#include <string>

#include "gyrorig/calib/scale_estimate.hpp"

namespace gyrorig::calib {

struct ScaleCorrection {
  double factor = 1.0;   // corrected Kc = Kc * factor
  double rel_std = 0.0;  // of the factor
  // A range the factor lies in, uniformly (min < max): the interval is then the union of
  // Kc's interval scaled by every factor in it. min == max: the factor is normal, and the
  // interval is rebuilt as value +- t95 * std_error.
  double min = 1.0, max = 1.0;
  std::string what;  // named in the estimate's uncertainty text
};

// `kc` times the factor, the standard errors combined in quadrature with Welch-Satterthwaite
// degrees of freedom (the correction's taken as infinite).
ScaleEstimate apply_correction(const ScaleEstimate& kc, const ScaleCorrection& correction);

}  // namespace gyrorig::calib
