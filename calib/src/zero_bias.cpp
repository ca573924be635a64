#include "gyrorig/calib/zero_bias.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "gyrorig/calib/stats.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {

std::vector<Eigen::Index> samples_in_windows(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                                             const std::vector<TimeWindow>& windows) {
  std::vector<Eigen::Index> out;
  for (Eigen::Index i = 0; i < t_s.size(); ++i) {
    for (const auto& w : windows) {
      if (t_s(i) >= w.start_s && t_s(i) <= w.end_s) {
        out.push_back(i);
        break;
      }
    }
  }
  return out;
}

ZeroBias estimate_zero_bias(const Eigen::Ref<const Eigen::VectorXd>& V,
                            const std::vector<std::vector<Eigen::Index>>& rest_windows,
                            double lsb_V) {
  ZeroBias zb;
  Eigen::Index total = 0;
  for (const auto& w : rest_windows) total += static_cast<Eigen::Index>(w.size());
  if (total < 10) {
    throw core::InputError("the rest period holds " + std::to_string(total) +
                           " samples; at least 10 are needed for the zero bias");
  }
  double sum = 0.0;
  Eigen::VectorXd all(total);
  Eigen::Index k = 0;
  for (const auto& w : rest_windows) {
    for (Eigen::Index i : w) {
      if (!std::isfinite(V(i))) throw core::InputError("a gyro sample at rest is not a number");
      all(k++) = V(i);
      sum += V(i);
    }
  }
  zb.value_V = sum / static_cast<double>(total);
  zb.n_samples = total;
  zb.std_V = std::sqrt(variance_of(all));

  // Variance of the pooled mean: sum over windows of (n_i / N)^2 * s_i^2 tau_i / n_i.
  double var_mean = 0.0, tau_weighted = 0.0;
  for (const auto& w : rest_windows) {
    const auto ni = static_cast<Eigen::Index>(w.size());
    if (ni < 2) continue;
    Eigen::VectorXd v(ni);
    for (Eigen::Index j = 0; j < ni; ++j) v(j) = V(w[static_cast<std::size_t>(j)]);
    const double tau = integrated_autocorrelation_time(v, ni / 4);
    const double share = static_cast<double>(ni) / static_cast<double>(total);
    var_mean += share * share * variance_of(v) * tau / static_cast<double>(ni);
    tau_weighted += share * tau;
  }
  zb.tau_samples = tau_weighted;
  if (lsb_V > 0.0) {
    const double s = zb.std_V;
    const double bound =
        lsb_V / core::kPi * std::exp(-2.0 * core::kPi * core::kPi * s * s / (lsb_V * lsb_V));
    var_mean += bound * bound / 3.0;
  }
  zb.std_error_V = std::sqrt(var_mean);
  return zb;
}

}  // namespace gyrorig::calib
