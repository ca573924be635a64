#include "gyrorig/calib/residuals.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "gyrorig/calib/stats.hpp"
#include "normal_equations.hpp"

namespace gyrorig::calib {

ResidualAnalysis analyze_residuals(const Eigen::Ref<const Eigen::VectorXd>& e,
                                   const Eigen::Ref<const Eigen::VectorXd>& theta,
                                   const Eigen::Ref<const Eigen::VectorXd>& omega) {
  ResidualAnalysis r;
  const Eigen::Index n = e.size();
  r.rms_V = std::sqrt(e.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(1, n)));
  if (n < 20) return r;
  r.tau_samples = integrated_autocorrelation_time(e, n / 4);
  const char* names[] = {"theta_deg", "omega_sq_dps2", "omega_cube_dps3"};
  constexpr int k = 4;
  Eigen::MatrixXd X(n, k);
  X.col(0).setOnes();
  X.col(1) = theta;
  X.col(2) = omega.array().square().matrix();
  X.col(3) = omega.array().cube().matrix();
  // Scale the columns to unit size so the normal equations stay well conditioned.
  Eigen::VectorXd scale(k);
  for (int j = 0; j < k; ++j) {
    scale(j) = std::max(1e-300, X.col(j).cwiseAbs().maxCoeff());
    X.col(j) /= scale(j);
  }
  const Eigen::MatrixXd XtX = gram(X);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(XtX);
  const Eigen::VectorXd b = ldlt.solve(cross(X, e));
  const Eigen::VectorXd fitted = X * b;
  const double sse = (e - fitted).squaredNorm();
  const double sst = (e.array() - e.mean()).square().sum();
  r.explained_fraction = sst > 0.0 ? std::max(0.0, 1.0 - sse / sst) : 0.0;
  const double sigma2 = sse / static_cast<double>(n - k);
  const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(k, k)) * sigma2 * r.tau_samples;
  for (int j = 1; j < k; ++j) {
    ResidualTerm t;
    t.name = names[j - 1];
    t.coefficient = b(j) / scale(j);
    t.peak_V = b(j);  // the column's largest magnitude is exactly its scale
    t.t_value = b(j) / std::sqrt(cov(j, j));
    r.terms.push_back(t);
  }
  return r;
}

}  // namespace gyrorig::calib
