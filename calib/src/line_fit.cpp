#include "gyrorig/calib/line_fit.hpp"

#include <cmath>
#include <limits>

namespace gyrorig::calib {

LineSums& LineSums::operator+=(const LineSums& o) {
  n += o.n;
  sx += o.sx;
  sy += o.sy;
  sxx += o.sxx;
  sxy += o.sxy;
  syy += o.syy;
  return *this;
}

LineSums LineSums::operator-(const LineSums& o) const {
  return {n - o.n, sx - o.sx, sy - o.sy, sxx - o.sxx, sxy - o.sxy, syy - o.syy};
}

std::vector<LineSums> line_prefix_sums(const Eigen::Ref<const Eigen::VectorXd>& x,
                                       const Eigen::Ref<const Eigen::VectorXd>& y, double x0,
                                       double y0) {
  std::vector<LineSums> p(static_cast<std::size_t>(x.size() + 1));
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double a = x(i) - x0, b = y(i) - y0;
    auto& s = p[static_cast<std::size_t>(i + 1)];
    s = p[static_cast<std::size_t>(i)];
    s += LineSums{1.0, a, b, a * a, a * b, b * b};
  }
  return p;
}

namespace {
struct Centred {
  double sxx, sxy, syy, mx, my;
};
Centred centred(const LineSums& s) {
  const double mx = s.sx / s.n, my = s.sy / s.n;
  return {s.sxx - s.n * mx * mx, s.sxy - s.n * mx * my, s.syy - s.n * my * my, mx, my};
}
}  // namespace

Line ols_line(const LineSums& s, double x0, double y0) {
  const Centred c = centred(s);
  Line l;
  l.slope = c.sxy / c.sxx;
  l.intercept = (c.my + y0) - l.slope * (c.mx + x0);
  return l;
}

Line deming_line(const LineSums& s, double lambda, double x0, double y0) {
  if (!std::isfinite(lambda)) return ols_line(s, x0, y0);
  const Centred c = centred(s);
  Line l;
  const double d = c.syy - lambda * c.sxx;
  // The root with the sign of sxy, written to avoid cancellation for either sign of d.
  const double root = std::sqrt(d * d + 4.0 * lambda * c.sxy * c.sxy);
  if (c.sxy == 0.0) {
    l.slope = 0.0;
  } else if (d >= 0.0) {
    l.slope = (d + root) / (2.0 * c.sxy);
  } else {
    l.slope = 2.0 * lambda * c.sxy / (root - d);
  }
  l.intercept = (c.my + y0) - l.slope * (c.mx + x0);
  return l;
}

double ols_slope_naive_std_error(const LineSums& s) {
  const Centred c = centred(s);
  if (s.n <= 2.0 || c.sxx <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double sse = std::max(0.0, c.syy - c.sxy * c.sxy / c.sxx);
  return std::sqrt(sse / (s.n - 2.0) / c.sxx);
}

}  // namespace gyrorig::calib
