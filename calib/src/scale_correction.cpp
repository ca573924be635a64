#include "gyrorig/calib/scale_correction.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace gyrorig::calib {

ScaleEstimate apply_correction(const ScaleEstimate& kc, const ScaleCorrection& c) {
  const double value = kc.value * c.factor;
  const double se_fit = std::abs(c.factor) * kc.std_error;
  const double se_corr = std::abs(value) * c.rel_std;
  const double se = std::hypot(se_fit, se_corr);
  const double dof = se_fit > 0.0 ? std::pow(se, 4) / (std::pow(se_fit, 4) / kc.dof) : kc.dof;
  std::string how = kc.uncertainty;
  if (se_corr > 0.0) how += " and " + c.what;
  ScaleEstimate out = scale_estimate(kc.method, t_estimate(value, se, dof, how));
  if (c.max > c.min) {
    const double ends[4] = {kc.ci95_lo * c.min, kc.ci95_lo * c.max, kc.ci95_hi * c.min,
                            kc.ci95_hi * c.max};
    out.ci95_lo = *std::min_element(ends, ends + 4);
    out.ci95_hi = *std::max_element(ends, ends + 4);
  }
  return out;
}

}  // namespace gyrorig::calib
