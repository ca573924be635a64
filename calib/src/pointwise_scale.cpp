#include "gyrorig/calib/pointwise_scale.hpp"

#include <cmath>

namespace gyrorig::calib {

PointwiseScale pointwise_scale(const Eigen::Ref<const Eigen::VectorXd>& V, double zero_bias_V,
                               const Eigen::Ref<const Eigen::VectorXd>& omega_dps,
                               double threshold_dps, Eigen::Index begin, Eigen::Index end) {
  PointwiseScale p;
  p.threshold_dps = threshold_dps;
  std::vector<double> kc;
  for (Eigen::Index i = begin; i < end; ++i) {
    if (std::abs(omega_dps(i)) > threshold_dps) {
      p.index.push_back(i);
      kc.push_back((V(i) - zero_bias_V) / omega_dps(i));
    }
  }
  p.kc_V_per_dps =
      Eigen::Map<const Eigen::VectorXd>(kc.data(), static_cast<Eigen::Index>(kc.size()));
  return p;
}

}  // namespace gyrorig::calib
