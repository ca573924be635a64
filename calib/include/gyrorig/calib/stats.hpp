#pragma once
// Small statistics used by every estimator: moments, quantiles, the integrated
// autocorrelation time that turns a correlated sample into an effective sample size, and the
// 95 % points of the normal and Student's t (distributions.hpp has the rest).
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

// The two-sided 95 % point of the standard normal (calib::normal_quantile(0.975) to the last bit).
inline constexpr double kZ95 = 1.959963984540054;

// The two-sided 95 % point of Student's t: student_t_quantile(0.975, dof), throwing
// std::domain_error unless dof > 0.
double student_t95(double dof);

}  // namespace gyrorig::calib
