#include "gyrorig/calib/stats.hpp"

#include <algorithm>
#include <cmath>

#include "gyrorig/calib/distributions.hpp"

namespace gyrorig::calib {

double mean_of(const Eigen::Ref<const Eigen::VectorXd>& x) {
  return x.size() == 0 ? 0.0 : x.mean();
}

double variance_of(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const Eigen::Index n = x.size();
  if (n < 2) return 0.0;
  const double m = x.mean();
  return (x.array() - m).square().sum() / static_cast<double>(n - 1);
}

double quantile_of(std::vector<double> values, double p) {
  if (values.empty()) return std::nan("");
  const double pos = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const double frac = pos - static_cast<double>(lo);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(lo), values.end());
  const double a = values[lo];
  if (frac == 0.0 || lo + 1 >= values.size()) return a;
  // The next order statistic is the smallest of the upper part.
  const double b =
      *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo) + 1, values.end());
  return a + frac * (b - a);
}

double integrated_autocorrelation_time(const Eigen::Ref<const Eigen::VectorXd>& x,
                                       Eigen::Index max_lag) {
  const Eigen::Index n = x.size();
  if (n < 4) return 1.0;
  const Eigen::VectorXd d = x.array() - x.mean();
  const double c0 = d.squaredNorm();
  if (c0 <= 0.0) return 1.0;
  auto rho = [&](Eigen::Index k) { return d.head(n - k).dot(d.tail(n - k)) / c0; };
  const Eigen::Index last = std::min(max_lag, n - 2);
  double sum_pairs = 0.0;  // sum of Gamma_m = rho_2m + rho_2m+1, Gamma_0 includes rho_0 = 1
  for (Eigen::Index m = 0; 2 * m + 1 <= last; ++m) {
    const double gamma = (m == 0 ? 1.0 : rho(2 * m)) + rho(2 * m + 1);
    if (gamma <= 0.0) break;
    sum_pairs += gamma;
  }
  return std::max(1.0, 2.0 * sum_pairs - 1.0);
}

double student_t95(double dof) { return student_t_quantile(0.975, dof); }

}  // namespace gyrorig::calib
