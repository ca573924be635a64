#pragma once
// Residual analysis of V = Kc * omega + ZB: what is left over, regressed on the terms a
// real gyro adds. Structure against theta or omega^2 is g-sensitivity (the board feels
// g sin(theta) tangentially and g cos(theta) + r omega^2 radially); against omega^3 it is
// scale-factor nonlinearity. theta^2 (from g cos theta) is left out: over a swing
// omega^2 + wn^2 theta^2 is nearly constant, so theta^2 and omega^2 cannot be told apart and
// omega^2 stands for both.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace gyrorig::calib {

struct ResidualTerm {
  std::string name;        // "theta_deg", "omega_sq_dps2", "omega_cube_dps3"
  double coefficient = 0;  // V per unit of the term
  double peak_V = 0;       // coefficient * the term's largest magnitude over the swing
  double t_value = 0;      // coefficient / its standard error (with the effective sample size)
};

struct ResidualAnalysis {
  double rms_V = 0.0;               // residual scatter
  double tau_samples = 1.0;         // its integrated autocorrelation time
  double explained_fraction = 0.0;  // share of the residual variance the terms explain
  std::vector<ResidualTerm> terms;
};

// residual = V - (Kc omega + ZB) over the samples given; terms fitted jointly with a
// constant. t-values use n / tau effective samples.
ResidualAnalysis analyze_residuals(const Eigen::Ref<const Eigen::VectorXd>& residual_V,
                                   const Eigen::Ref<const Eigen::VectorXd>& theta_deg,
                                   const Eigen::Ref<const Eigen::VectorXd>& omega_dps);

}  // namespace gyrorig::calib
