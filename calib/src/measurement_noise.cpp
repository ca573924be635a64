#include "measurement_noise.hpp"

#include <algorithm>
#include <cmath>

namespace gyrorig::calib {

using Eigen::Index;
using Eigen::VectorXd;

double pooled_variance(const VectorXd& x, const std::vector<std::vector<Index>>& windows) {
  double ss = 0.0;
  Index dof = 0;
  for (const auto& w : windows) {
    if (w.size() < 2) continue;
    double m = 0.0;
    for (Index i : w) m += x(i);
    m /= static_cast<double>(w.size());
    for (Index i : w) ss += (x(i) - m) * (x(i) - m);
    dof += static_cast<Index>(w.size()) - 1;
  }
  return dof > 0 ? ss / static_cast<double>(dof) : 0.0;
}

double white_noise_gain(const ZplpDesign& z, bool differentiated) {
  VectorXd g = zero_phase_kernel(z);
  if (!differentiated) return g.squaredNorm();
  // Central difference [1, 0, -1] * fs / 2 convolved with the kernel.
  VectorXd d = VectorXd::Zero(g.size() + 2);
  d.head(g.size()) += g;
  d.tail(g.size()) -= g;
  d *= 0.5 * z.sample_rate_Hz;
  return d.squaredNorm();
}

double filtered_noise_variance(const VectorXd& raw, const VectorXd& filtered,
                               const RestSamples& rest, double lsb, double gain) {
  double v = std::max(pooled_variance(raw, rest.windows), std::pow(lsb, 2) / 12.0) * gain;
  if (!rest.inner.empty()) v = std::max(v, pooled_variance(filtered, rest.inner));
  return v;
}

}  // namespace gyrorig::calib
