#include "gyrorig/calib/pot_static.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "gyrorig/core/error.hpp"
#include "normal_equations.hpp"

namespace gyrorig::calib {
namespace {

// Angles are protractor set points; equal within a micro-degree means the same set point.
long angle_key(double angle_deg) { return std::lround(angle_deg * 1e6); }

double polyval(const Eigen::VectorXd& c, double x) {
  double y = 0.0;
  for (Eigen::Index k = c.size() - 1; k >= 0; --k) y = y * x + c(k);
  return y;
}

double polyder(const Eigen::VectorXd& c, double x) {
  double y = 0.0;
  for (Eigen::Index k = c.size() - 1; k >= 1; --k) y = y * x + static_cast<double>(k) * c(k);
  return y;
}

// Least squares polynomial of `order` (column-pivoted QR on a Vandermonde matrix of angles
// scaled to [-1, 1], so high orders stay well conditioned), returned in unscaled powers with
// the OLS covariance sigma^2 (A'A)^-1 transformed alike.
struct Poly {
  Eigen::VectorXd c;
  Eigen::MatrixXd cov;
};

Poly fit_polynomial(const Eigen::VectorXd& x, const Eigen::VectorXd& y, int order) {
  const double scale = std::max(1e-12, x.cwiseAbs().maxCoeff());
  Eigen::MatrixXd A(x.size(), order + 1);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    double p = 1.0;
    for (int k = 0; k <= order; ++k) {
      A(i, k) = p;
      p *= x(i) / scale;
    }
  }
  const Eigen::VectorXd b = A.colPivHouseholderQr().solve(y);
  const double sse = (y - A * b).squaredNorm();
  const double dof = static_cast<double>(x.size() - order - 1);
  const Eigen::MatrixXd AtA = gram(A);
  const Eigen::MatrixXd cov_b =
      AtA.ldlt().solve(Eigen::MatrixXd::Identity(order + 1, order + 1)) * (sse / dof);
  Eigen::VectorXd d(order + 1);
  for (int k = 0; k <= order; ++k) d(k) = 1.0 / std::pow(scale, k);
  Poly out;
  out.c = b.cwiseProduct(d);
  out.cov = d.asDiagonal() * cov_b * d.asDiagonal();
  return out;
}

// The table's columns as vectors, with its distinct set angles and trials.
struct TablePoints {
  Eigen::VectorXd x, y;  // angle (the reference's), voltage
  Eigen::VectorXd set;   // the protractor's set angle, which groups the trials
  std::set<long> angles;
  std::set<int> trials;
};

TablePoints table_points(const PotStaticTable& table) {
  const auto n = static_cast<Eigen::Index>(table.angle_deg.size());
  if (table.pot_V.size() != table.angle_deg.size() ||
      table.trial.size() != table.angle_deg.size()) {
    throw core::InputError("pot static table: columns of different lengths");
  }
  const bool other = !table.reference_angle_deg.empty();
  if (other && table.reference_angle_deg.size() != table.angle_deg.size()) {
    throw core::InputError("pot static table: reference angles of a different length");
  }
  TablePoints p;
  p.x.resize(n);
  p.y.resize(n);
  p.set.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    p.set(i) = table.angle_deg[k];
    p.x(i) = other ? table.reference_angle_deg[k] : p.set(i);
    p.y(i) = table.pot_V[k];
    if (!std::isfinite(p.x(i)) || !std::isfinite(p.y(i)) || !std::isfinite(p.set(i))) {
      throw core::InputError("pot static table row " + std::to_string(i + 1) + " is not a number");
    }
    p.angles.insert(angle_key(p.set(i)));
    p.trials.insert(table.trial[static_cast<std::size_t>(i)]);
  }
  return p;
}

// The straight line in closed form (the paper's regression); returns the voltage's sum of
// squares about its mean, which the curve's r2 is measured against.
double fit_line(const TablePoints& p, PotFit& fit) {
  const auto n = p.x.size();
  const double mx = p.x.mean(), my = p.y.mean();
  const double sxx = (p.x.array() - mx).square().sum();
  const double sxy = ((p.x.array() - mx) * (p.y.array() - my)).sum();
  const double syy = (p.y.array() - my).square().sum();
  fit.slope_V_per_deg = sxy / sxx;
  fit.offset_V = my - fit.slope_V_per_deg * mx;
  if (!(std::abs(fit.slope_V_per_deg) > 0.0) || syy <= 0.0) {
    throw core::InputError(
        "pot static table: the voltage does not change with the angle; check the "
        "potentiometer wiring");
  }
  const double sse_line = std::max(0.0, syy - sxy * sxy / sxx);
  fit.slope_std_error_V_per_deg =
      n > 2 ? std::sqrt(sse_line / static_cast<double>(n - 2) / sxx) : 0.0;
  return syy;
}

void fit_curve(const TablePoints& p, double syy, PotFit& fit) {
  const auto n = p.x.size();
  const Poly poly = fit_polynomial(p.x, p.y, fit.order);
  if (fit.order == 1) {
    // The closed form (equal to rounding), so the reported line is the textbook one.
    fit.coefficients = Eigen::Vector2d(fit.offset_V, fit.slope_V_per_deg);
  } else {
    fit.coefficients = poly.c;
  }
  fit.coefficient_covariance = poly.cov;
  double sse = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    sse += std::pow(p.y(i) - polyval(fit.coefficients, p.x(i)), 2);
  }
  fit.r2 = 1.0 - sse / syy;
  fit.residual_std_V = std::sqrt(sse / static_cast<double>(n - fit.order - 1));
}

// Per set angle: scatter across trials and the mean's distance from the line.
void per_angle_spread(const TablePoints& p, const PotStaticTable& table, PotFit& fit) {
  std::map<long, std::vector<double>> by_angle;
  std::map<long, double> x_sum;  // the reference's mean angle at each set point
  for (Eigen::Index i = 0; i < p.x.size(); ++i) {
    by_angle[angle_key(p.set(i))].push_back(p.y(i));
    x_sum[angle_key(p.set(i))] += p.x(i);
  }
  const bool other = !table.reference_angle_deg.empty();
  double max_dev = 0.0;
  fit.max_std_V = 0.0;
  for (const auto& [key, v] : by_angle) {
    const Eigen::Map<const Eigen::VectorXd> vv(v.data(), static_cast<Eigen::Index>(v.size()));
    const double m = vv.mean();
    if (vv.size() > 1) {
      fit.max_std_V = std::max(fit.max_std_V,
                               std::sqrt((vv.array() - m).square().sum() / double(vv.size() - 1)));
    }
    const double a =
        other ? x_sum[key] / static_cast<double>(v.size()) : static_cast<double>(key) * 1e-6;
    max_dev = std::max(max_dev, std::abs(m - (fit.slope_V_per_deg * a + fit.offset_V)));
  }
  if (fit.n_trials < 2) fit.max_std_V = std::nan("");
  const double span = std::abs(fit.slope_V_per_deg) * (fit.angle_max_deg - fit.angle_min_deg);
  fit.nonlinearity_pct_fs = 100.0 * max_dev / span;
  fit.max_hold_std_V = 0.0;
  for (double s : table.pot_std_V) {
    if (std::isfinite(s)) fit.max_hold_std_V = std::max(fit.max_hold_std_V, s);
  }
}

// The reference's errors common to every hold: each column moves every angle at once, so
// the fit is made again on the moved angles and the coefficients' change, one standard
// deviation of that error, joins their covariance (and the line's slope error) in quadrature.
void add_systematic(const TablePoints& p, const Eigen::MatrixXd& sys, PotFit& fit) {
  if (sys.cols() == 0) return;
  if (sys.rows() != p.x.size()) {
    throw core::InputError("pot static table: systematic angle errors of a different length");
  }
  const auto line_slope = [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    const Eigen::ArrayXd dx = x.array() - x.mean();
    return (dx * (y.array() - y.mean())).sum() / dx.square().sum();
  };
  const Poly base = fit_polynomial(p.x, p.y, fit.order);
  const double base_slope = line_slope(p.x, p.y);
  double var_slope = 0.0;
  for (Eigen::Index k = 0; k < sys.cols(); ++k) {
    const Eigen::VectorXd x = p.x + sys.col(k);
    const Eigen::VectorXd dc = fit_polynomial(x, p.y, fit.order).c - base.c;
    fit.coefficient_covariance += dc * dc.transpose();
    var_slope += std::pow(line_slope(x, p.y) - base_slope, 2);
  }
  fit.slope_systematic_std_V_per_deg = std::sqrt(var_slope);
  fit.slope_std_error_V_per_deg = std::hypot(fit.slope_std_error_V_per_deg, std::sqrt(var_slope));
}

}  // namespace

PotFit fit_pot_static(const PotStaticTable& table, int order) {
  if (order < 0 || order > 5) {
    throw core::InputError("pot fit order " + std::to_string(order) + " is not in 0 (auto)..5");
  }
  const TablePoints p = table_points(table);
  const Eigen::Index n = p.x.size();
  std::string rule = "as asked";
  if (order == 0) {
    order = p.angles.size() >= 6 && n >= 8 ? 3 : 1;
    rule = order == 3 ? "auto: cubic (6 or more angles)" : "auto: line (fewer than 6 angles)";
  }
  if (n < order + 2 || static_cast<int>(p.angles.size()) < order + 1) {
    throw core::InputError("pot static table: " + std::to_string(n) + " points at " +
                           std::to_string(p.angles.size()) + " angles are too few for an order-" +
                           std::to_string(order) + " fit; hold the pendulum at more angles");
  }

  PotFit fit;
  fit.order = order;
  fit.order_rule = rule;
  fit.from_table = true;
  fit.n_points = static_cast<int>(n);
  fit.n_trials = static_cast<int>(p.trials.size());
  fit.n_angles = static_cast<int>(p.angles.size());
  fit.angle_min_deg = p.x.minCoeff();
  fit.angle_max_deg = p.x.maxCoeff();
  fit.reference = table.reference;
  fit.tilt = table.tilt;
  const double syy = fit_line(p, fit);
  fit_curve(p, syy, fit);
  per_angle_spread(p, table, fit);
  add_systematic(p, table.reference_systematic_deg, fit);
  return fit;
}

PotFit pot_fit_from_line(double slope_V_per_deg, double offset_V) {
  if (!std::isfinite(slope_V_per_deg) || !std::isfinite(offset_V) || slope_V_per_deg == 0.0) {
    throw core::InputError("the pot slope must be a non-zero number and the offset a number");
  }
  PotFit fit;
  fit.order = 1;
  fit.slope_V_per_deg = slope_V_per_deg;
  fit.offset_V = offset_V;
  fit.coefficients = Eigen::Vector2d(offset_V, slope_V_per_deg);
  fit.r2 = std::nan("");
  fit.residual_std_V = std::nan("");
  fit.max_std_V = std::nan("");
  fit.max_hold_std_V = std::nan("");
  fit.nonlinearity_pct_fs = std::nan("");
  fit.slope_std_error_V_per_deg = 0.0;
  fit.order_rule = "given";
  fit.angle_min_deg = -90.0;
  fit.angle_max_deg = 90.0;
  return fit;
}

double pot_slope_rel_std(const PotFit& fit, const Eigen::Ref<const Eigen::VectorXd>& g) {
  const auto m = fit.coefficients.size();
  if (fit.coefficient_covariance.rows() != m || g.size() != m) return 0.0;
  const double slope = g.dot(fit.coefficients);
  const double var = g.dot(fit.coefficient_covariance * g);
  return slope != 0.0 && var > 0.0 ? std::sqrt(var) / std::abs(slope) : 0.0;
}

double pot_angle_deg(const PotFit& fit, double volts) {
  const double linear = (volts - fit.offset_V) / fit.slope_V_per_deg;
  if (fit.order == 1) return linear;
  // Newton on the polynomial from the linear inverse: a few steps reach machine precision
  // for the gentle curvature of a potentiometer.
  double a = linear;
  for (int it = 0; it < 20; ++it) {
    const double d = polyder(fit.coefficients, a);
    if (d == 0.0) break;
    const double step = (polyval(fit.coefficients, a) - volts) / d;
    a -= step;
    if (std::abs(step) < 1e-12 * (1.0 + std::abs(a))) break;
  }
  return a;
}

Eigen::VectorXd pot_angles_deg(const PotFit& fit, const Eigen::Ref<const Eigen::VectorXd>& volts) {
  if (fit.order == 1) {
    return ((volts.array() - fit.offset_V) / fit.slope_V_per_deg).matrix();
  }
  Eigen::VectorXd out(volts.size());
  for (Eigen::Index i = 0; i < volts.size(); ++i) out(i) = pot_angle_deg(fit, volts(i));
  return out;
}

double pot_deg_per_V(const PotFit& fit, double volts) {
  if (fit.order == 1) return 1.0 / fit.slope_V_per_deg;
  return 1.0 / polyder(fit.coefficients, pot_angle_deg(fit, volts));
}

}  // namespace gyrorig::calib
