#pragma once
// Step 3: the pendulum's angular speed by differentiating its angle.
#include <Eigen/Core>

namespace gyrorig::calib {

// Derivative of a uniformly sampled signal: fourth-order (five-point) central differences
// inside, three-point central next to the ends, second-order one-sided differences at the
// ends. Central differences have no delay, so the reference rate stays aligned with the gyro.
Eigen::VectorXd differentiate(const Eigen::Ref<const Eigen::VectorXd>& x, double sample_rate_Hz);

}  // namespace gyrorig::calib
