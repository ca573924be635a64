#pragma once
// Step 6: the paper's pointwise scale factor Kc(t) = (V(t) - ZB) / omega_p(t).
#include <Eigen/Core>
#include <vector>

namespace gyrorig::calib {

struct PointwiseScale {
  double threshold_dps = 0.0;
  std::vector<Eigen::Index> index;  // samples used (|omega_p| > threshold), increasing
  Eigen::VectorXd kc_V_per_dps;     // Kc at those samples
};

// Over samples [begin, end): only where |omega_p| > threshold_dps, since near the turning
// points the ratio is noise over almost nothing.
PointwiseScale pointwise_scale(const Eigen::Ref<const Eigen::VectorXd>& V, double zero_bias_V,
                               const Eigen::Ref<const Eigen::VectorXd>& omega_dps,
                               double threshold_dps, Eigen::Index begin, Eigen::Index end);

}  // namespace gyrorig::calib
