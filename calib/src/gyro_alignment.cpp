#include "gyro_alignment.hpp"

#include <algorithm>
#include <cmath>

#include "gyrorig/calib/delay.hpp"

namespace gyrorig::calib {

using Eigen::Index;

AlignedGyro align_gyro(const Eigen::VectorXd& V, const ZplpDesign& zplp,
                       const Eigen::VectorXd& omega_dps, const Swing& sw,
                       const CalibrationOptions& opt) {
  const double fs = zplp.sample_rate_Hz;
  AlignedGyro out;
  out.filtered = zero_phase_filter(zplp, V);
  out.filtered_aligned = out.filtered;
  out.raw_aligned = V;
  if (opt.compensate_delay) {
    const auto max_lag = std::max<Index>(1, static_cast<Index>(std::lround(opt.max_delay_s * fs)));
    const double d = estimate_delay_samples(omega_dps, out.filtered, sw.begin, sw.end, max_lag);
    out.delay_s = d / fs;
    out.filtered_aligned = advance_signal(out.filtered, d);
    out.raw_aligned = advance_signal(V, d);
  }
  return out;
}

}  // namespace gyrorig::calib
