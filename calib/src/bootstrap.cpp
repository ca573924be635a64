#include "gyrorig/calib/bootstrap.hpp"

#include <algorithm>
#include <cmath>

#include "gyrorig/calib/estimate.hpp"
#include "gyrorig/calib/stats.hpp"

namespace gyrorig::calib {

Eigen::Index block_length(Eigen::Index n, double tau) {
  const double lo = std::cbrt(static_cast<double>(n));
  const double hi = std::max(1.0, static_cast<double>(n) / 10.0);
  const double L = std::clamp(3.0 * tau, lo, hi);
  return std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::ceil(L)));
}

void draw_block_starts(Rng& rng, Eigen::Index n, Eigen::Index L, std::vector<Eigen::Index>& out) {
  const Eigen::Index blocks = std::max<Eigen::Index>(1, n / L);
  const auto choices = static_cast<std::uint64_t>(n - L + 1);
  out.resize(static_cast<std::size_t>(blocks));
  for (auto& s : out) s = static_cast<Eigen::Index>(rng.below(choices));
}

BootstrapSpread summarize_replicates(const std::vector<double>& replicates) {
  BootstrapSpread s;
  if (replicates.size() < 2) return s;
  const Eigen::Map<const Eigen::VectorXd> r(replicates.data(),
                                            static_cast<Eigen::Index>(replicates.size()));
  s.std_error = std::sqrt(variance_of(r));
  s.p025 = quantile_of(replicates, 0.025);
  s.p975 = quantile_of(replicates, 0.975);
  return s;
}

Estimate normal_estimate(double value, double std_error, std::string uncertainty) {
  Estimate e;
  e.value = value;
  e.std_error = std_error;
  e.ci95_lo = value - kZ95 * std_error;
  e.ci95_hi = value + kZ95 * std_error;
  e.uncertainty = std::move(uncertainty);
  return e;
}

Estimate t_estimate(double value, double std_error, double dof, std::string uncertainty) {
  Estimate e = normal_estimate(value, std_error, std::move(uncertainty));
  e.dof = dof;
  const double k = student_t95(dof);
  e.ci95_lo = value - k * std_error;
  e.ci95_hi = value + k * std_error;
  return e;
}

}  // namespace gyrorig::calib
