#pragma once
// Small statistics used by every estimator: moments, quantiles, and the integrated
// autocorrelation time that turns a correlated sample into an effective sample size.
#include <Eigen/Core>
#include <vector>

namespace gyrorig::calib {

double mean_of(const Eigen::Ref<const Eigen::VectorXd>& x);
// Unbiased (n - 1) variance; 0 for fewer than two samples.
double variance_of(const Eigen::Ref<const Eigen::VectorXd>& x);
// Quantile with linear interpolation between order statistics (Hyndman-Fan type 7, the
// default of R and numpy). `values` is taken by value because it is partially sorted.
double quantile_of(std::vector<double> values, double p);

// tau = 1 + 2 * sum_k rho_k, summed with Geyer's initial positive sequence rule (pairs
// rho_2m + rho_2m+1 while positive), so var(mean) = var / n * tau. 1 for white noise, > 1
// for low-pass (positively correlated) noise. Never below 1: negatively correlated noise is
// treated as white (conservative). Looks at lags up to max_lag.
double integrated_autocorrelation_time(const Eigen::Ref<const Eigen::VectorXd>& x,
                                       Eigen::Index max_lag);

// The two-sided 95 % point of the standard normal.
inline constexpr double kZ95 = 1.959963984540054;

// The two-sided 95 % point of Student's t with `dof` degrees of freedom (the 0.975
// quantile), by the Cornish-Fisher expansion in 1 / dof to the fourth term: low by 0.12 % at
// 3 degrees of freedom, 1e-4 at 5, 4e-6 at 10 and less beyond (the block bootstraps here have
// 10 or more); kZ95 for infinite dof.
double student_t95(double dof);

}  // namespace gyrorig::calib
