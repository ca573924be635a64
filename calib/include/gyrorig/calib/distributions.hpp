#pragma once
// The normal, Student t and chi-square distributions the intervals and the NEES band need,
// by Boost.Math (to a few ulps) behind plain functions, so no public header carries Boost.
// Every argument outside its domain throws std::domain_error, never a NaN.
namespace gyrorig::calib {

// The p quantile of the standard normal, 0 < p < 1.
double normal_quantile(double p);

// The p quantile of Student's t with dof > 0 degrees of freedom (not necessarily whole:
// Welch-Satterthwaite's), 0 < p < 1; infinite dof is the normal's.
double student_t_quantile(double p, double dof);

// The chi-square CDF with dof > 0 degrees of freedom at x (0 for x <= 0). A sum of N squared
// standard normal errors is chi-square with N degrees of freedom, so an honest interval's
// NEES over N seeds falls inside [q((1 - p) / 2), q((1 + p) / 2)] with probability p.
double chi_square_cdf(double x, double dof);

// The p quantile (0 < p < 1) of chi-square with dof > 0 degrees of freedom.
double chi_square_quantile(double p, double dof);

}  // namespace gyrorig::calib
