#pragma once
// The chi-square distribution, for the NEES criterion: a sum of N squared standard normal
// errors is chi-square with N degrees of freedom, so an honest interval's NEES over N seeds
// falls inside [q((1 - p) / 2), q((1 + p) / 2)] with probability p.
namespace gyrorig::validate {

// The regularized lower incomplete gamma P(a, x) for a > 0, x >= 0 (series below a + 1,
// Lentz's continued fraction above), to about 1e-14.
double regularized_gamma_p(double a, double x);

// The chi-square CDF with `dof` degrees of freedom at x.
double chi_square_cdf(double x, double dof);

// The p quantile (0 < p < 1) of chi-square with `dof` > 0 degrees of freedom, by bisection on
// the CDF to a relative 1e-12.
double chi_square_quantile(double p, double dof);

}  // namespace gyrorig::validate
