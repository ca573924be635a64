#pragma once
// The normal equations of a tall least-squares problem, X'X and X'y, one dot product per
// entry. Eigen's general matrix product, which X.transpose() * X becomes once X is tall,
// cuts the long dimension into blocks sized from the CPU's cache sizes as CPUID reports them
// at run time, so the order of summation, and so the last bits of every sum, followed the
// machine: an L1 data cache of 48 KiB and one of 32 KiB gave calibration.json files that
// differ from the 12th significant digit (docs/reliability.md). A dot product's order is
// fixed when the library is compiled, the same on every x86-64 machine.
#include <Eigen/Core>

namespace gyrorig::calib {

inline Eigen::MatrixXd gram(const Eigen::Ref<const Eigen::MatrixXd>& X) {
  const Eigen::Index k = X.cols();
  Eigen::MatrixXd G(k, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) G(i, j) = G(j, i) = X.col(i).dot(X.col(j));
  }
  return G;
}

inline Eigen::VectorXd cross(const Eigen::Ref<const Eigen::MatrixXd>& X,
                             const Eigen::Ref<const Eigen::VectorXd>& y) {
  Eigen::VectorXd b(X.cols());
  for (Eigen::Index i = 0; i < X.cols(); ++i) b(i) = X.col(i).dot(y);
  return b;
}

}  // namespace gyrorig::calib
