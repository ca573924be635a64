#include "gyro_zero_bias.hpp"

#include <algorithm>
#include <cmath>

namespace gyrorig::calib {

using Eigen::Index;

ZeroBiasStep zero_bias_at_rest(const Eigen::VectorXd& V, const RestSamples& rest, double lsb_V) {
  ZeroBiasStep step;
  step.zero_bias = estimate_zero_bias(V, rest.windows, lsb_V);
  step.zero_bias_V =
      normal_estimate(step.zero_bias.value_V, step.zero_bias.std_error_V, "effective sample size");
  return step;
}

double swing_bias_shift(const Eigen::VectorXd& v_sw, const Eigen::VectorXd& omega_sw,
                        const Line& ls, double zb, double fs) {
  const Index n_sw = v_sw.size();
  const Index win = std::max<Index>(1, static_cast<Index>(std::lround(5.0 * fs)));
  double ss = 0.0;
  Index nw = 0;
  for (Index a = 0; a + win <= n_sw; a += win) {
    const double b = (v_sw.segment(a, win) - ls.slope * omega_sw.segment(a, win)).mean();
    ss += (b - zb) * (b - zb);
    ++nw;
  }
  return nw > 0 ? std::sqrt(ss / static_cast<double>(nw)) : std::abs(ls.intercept - zb);
}

}  // namespace gyrorig::calib
