#pragma once
// Straight-line fits y = slope * x + intercept from sufficient statistics, so that a
// bootstrap replicate costs one sum over blocks instead of one over samples.
#include <Eigen/Core>
#include <vector>

namespace gyrorig::calib {

// Sums of x, y and their products; x and y are shifted by (x0, y0) before summing so the
// centred moments keep their digits.
struct LineSums {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  LineSums& operator+=(const LineSums& o);
  LineSums operator-(const LineSums& o) const;
};

struct Line {
  double slope = 0.0;
  double intercept = 0.0;  // in the unshifted coordinates
};

// Prefix sums P[i] = sums of samples [0, i) of the shifted x, y: P has n + 1 entries.
std::vector<LineSums> line_prefix_sums(const Eigen::Ref<const Eigen::VectorXd>& x,
                                       const Eigen::Ref<const Eigen::VectorXd>& y, double x0,
                                       double y0);

// Ordinary least squares of y on x.
Line ols_line(const LineSums& s, double x0 = 0.0, double y0 = 0.0);

// Deming regression (errors in both variables) with lambda = var(y error) / var(x error);
// lambda = infinity gives OLS of y on x, lambda = 0 OLS of x on y. For x and y scaled by
// their error standard deviations this is total least squares.
Line deming_line(const LineSums& s, double lambda, double x0 = 0.0, double y0 = 0.0);

// OLS standard error of the slope assuming independent residuals (for reference only: the
// residuals of a filtered signal are not independent).
double ols_slope_naive_std_error(const LineSums& s);

}  // namespace gyrorig::calib
