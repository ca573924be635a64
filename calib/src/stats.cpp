#include "gyrorig/calib/stats.hpp"

#include <algorithm>
#include <cmath>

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

double student_t95(double dof) {
  if (!(dof < 1e12)) return kZ95;
  const double z = kZ95, z2 = z * z;
  const double g1 = (z2 + 1.0) * z / 4.0;
  const double g2 = ((5.0 * z2 + 16.0) * z2 + 3.0) * z / 96.0;
  const double g3 = (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) * z / 384.0;
  const double g4 =
      ((((79.0 * z2 + 776.0) * z2 + 1482.0) * z2 - 1920.0) * z2 - 945.0) * z / 92160.0;
  const double v = dof;
  return z + g1 / v + g2 / (v * v) + g3 / (v * v * v) + g4 / (v * v * v * v);
}

}  // namespace gyrorig::calib
