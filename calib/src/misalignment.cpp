// The gyros' misalignment and cross-axis matrix and g-sensitivity from rate-table mountings
// (docs/campaigns.md, "Figures of merit").
#include "gyrorig/calib/misalignment.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <string>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/fields.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {

namespace {

constexpr const char* kAxisNames[] = {"x", "y", "z"};
// A table axis is a unit vector to this, and a mounting is along a board axis when within it:
// far above rounding, far below any real mounting's deliberate tilt.
constexpr double kUnitTolerance = 1e-6;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A direction the mountings' normal matrix sees with less than this of its largest
// eigenvalue (1e-6 of the singular value) is unobservable: its slope would be divided out of
// noise 1e6 times larger than the others'.
constexpr double kRankTolerance = 1e-12;

std::string fail(const std::string& what) { return "misalignment: " + what; }

void check_positive(double v, const std::string& what) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw core::InputError(fail(what + " " + core::format_number(v) + " is not finite and > 0"));
  }
}

void check_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw core::InputError(fail(what + " is not finite"));
}

void check_channels(const std::vector<GyroChannel>& channels) {
  std::set<std::string> names;
  for (const auto& c : channels) {
    if (c.own_axis < 0 || c.own_axis > 2) {
      throw core::InputError(fail("channel " + c.name + ": own axis " + std::to_string(c.own_axis) +
                                  " is not 0, 1 or 2"));
    }
    if (!names.insert(c.name).second) {
      throw core::InputError(fail("channel " + c.name + " is given twice"));
    }
  }
}

void check_mountings(const std::vector<Mounting>& mountings,
                     const std::vector<GyroChannel>& channels) {
  std::set<std::string> names;
  for (const auto& m : mountings) {
    const std::string where = "mounting " + m.name;
    if (!names.insert(m.name).second) throw core::InputError(fail(where + " is given twice"));
    if (!m.table_axis.allFinite() || std::abs(m.table_axis.norm() - 1.0) > kUnitTolerance) {
      throw core::InputError(fail(where + ": the table axis is not a finite unit vector"));
    }
    if (m.channels.size() != channels.size()) {
      throw core::InputError(fail(where + ": " + std::to_string(m.channels.size()) +
                                  " channel lines for " + std::to_string(channels.size()) +
                                  " channels"));
    }
    for (std::size_t i = 0; i < channels.size(); ++i) {
      const ChannelLine& l = m.channels[i];
      const std::string at = where + ", channel " + channels[i].name;
      check_finite(l.slope_V_per_dps, at + ": the slope");
      check_finite(l.bias_V, at + ": the bias");
      check_positive(l.slope_std_error_V_per_dps, at + ": the slope's standard error");
      check_positive(l.bias_std_error_V, at + ": the bias' standard error");
      if (!(l.bias_dof > 0.0)) {  // NaN too; infinite is known
        throw core::InputError(fail(at + ": the bias' degrees of freedom " +
                                    core::format_number(l.bias_dof) + " are not above 0"));
      }
    }
  }
}

// A null direction to 4 digits, its rounding-level components as 0 and its first nonzero one
// positive, so the same direction always reads the same.
std::string direction_text(Eigen::Vector3d v) {
  v = (v.array().abs() < kUnitTolerance).select(0.0, v);
  for (int k = 0; k < 3; ++k) {
    if (v(k) == 0.0) continue;
    if (v(k) < 0.0) v = -v;
    break;
  }
  std::string out = "(";
  for (int k = 0; k < 3; ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v(k) + 0.0);  // + 0.0: no "-0"
    out += buf;
    out += k < 2 ? ", " : ")";
  }
  return out;
}

// The directions the mountings leave unobservable (the null space of their axes), named by
// board axis when the null space is made of whole axes, else by its basis vectors.
void check_span(const std::vector<Mounting>& mountings) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  for (const auto& m : mountings) normal += m.table_axis * m.table_axis.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(normal);
  const double largest = eig.eigenvalues()(2);
  std::vector<Eigen::Vector3d> null;
  for (int k = 0; k < 3; ++k) {
    if (!(eig.eigenvalues()(k) > kRankTolerance * largest))
      null.push_back(eig.eigenvectors().col(k));
  }
  if (null.empty()) return;
  Eigen::Matrix3d projector = Eigen::Matrix3d::Zero();
  for (const auto& v : null) projector += v * v.transpose();
  std::vector<std::string> named;
  for (int k = 0; k < 3; ++k) {
    if (projector(k, k) > 1.0 - kUnitTolerance) named.push_back(kAxisNames[k]);
  }
  std::string what;
  if (named.size() == null.size()) {
    for (std::size_t i = 0; i < named.size(); ++i) {
      what += i == 0 ? "" : i + 1 == named.size() ? " and " : ", ";
      what += named[i];
    }
    what = "the board's " + what + (named.size() == 1 ? " axis is" : " axes are");
  } else {
    for (std::size_t i = 0; i < null.size(); ++i) {
      what += i == 0 ? "" : " and ";
      what += direction_text(null[i]);
    }
    what = "the board's direction" + std::string(null.size() == 1 ? " " : "s ") + what +
           (null.size() == 1 ? " is" : " are");
  }
  throw core::InputError(
      fail("the " + std::to_string(mountings.size()) + " mountings' table axes do not span 3-D: " +
           what + " unobservable (mount the table along " + (null.size() == 1 ? "it)" : "each)")));
}

// The weighted mean of the biases of the mountings along `dir`, its variance 1 / sum w and
// its Welch-Satterthwaite degrees of freedom (sum w)^2 / sum (w^2 / dof); none when no
// mounting is along it.
struct BiasAlong {
  double mean_V = 0.0, var_V2 = 0.0, dof = 0.0;
};
std::optional<BiasAlong> bias_along(const std::vector<Mounting>& mountings, std::size_t channel,
                                    const Eigen::Vector3d& dir) {
  double sw = 0.0, swb = 0.0, sw2_dof = 0.0;
  for (const auto& m : mountings) {
    if ((m.table_axis - dir).cwiseAbs().maxCoeff() > kUnitTolerance) continue;
    const ChannelLine& l = m.channels[channel];
    const double w = 1.0 / (l.bias_std_error_V * l.bias_std_error_V);
    sw += w;
    swb += w * l.bias_V;
    sw2_dof += w * w / l.bias_dof;
  }
  if (sw == 0.0) return std::nullopt;
  return BiasAlong{swb / sw, 1.0 / sw, sw2_dof > 0.0 ? sw * sw / sw2_dof : kInfinity};
}

constexpr const char* kHow = "the mountings' slope standard errors, first-order propagation";

void fill_ratios(ChannelMisalignment& c) {
  const int o = c.own_axis;
  const double so = c.sensitivity_V_per_dps(o);
  c.T_row = c.sensitivity_V_per_dps / so;
  c.T_row(o) = 1.0;
  for (int j = 0; j < 3; ++j) {
    if (j == o) {
      c.misalignment_deg[std::size_t(j)] = normal_estimate(0.0, 0.0, kHow);
      continue;
    }
    // t = s_j / s_o: dt/ds_j = 1 / s_o, dt/ds_o = -t / s_o.
    const double t = c.T_row(j);
    const Eigen::Matrix3d& P = c.covariance;
    const double var = (P(j, j) - 2.0 * t * P(j, o) + t * t * P(o, o)) / (so * so);
    c.T_row_std_error(j) = std::sqrt(std::max(0.0, var));
    c.misalignment_deg[std::size_t(j)] =
        normal_estimate(core::rad_to_deg(std::atan(t)),
                        core::rad_to_deg(c.T_row_std_error(j) / (1.0 + t * t)), kHow);
  }
}

// (b(+u) - b(-u)) / (2 K): the bias difference over a 2 g flip of the specific force along u.
// Var = (Var b+ + Var b-) / (4 K^2) + g^2 Var K / K^2; K's slopes and the intercepts are
// taken as independent (they are for a line over +- rates: its mean rate is zero).
void fill_g_sensitivity(ChannelMisalignment& c, const std::vector<Mounting>& mountings,
                        std::size_t channel) {
  const double K = c.scale_V_per_dps.value, var_K = c.covariance(c.own_axis, c.own_axis);
  for (int u = 0; u < 3; ++u) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(u);
    const auto up = bias_along(mountings, channel, e), down = bias_along(mountings, channel, -e);
    if (!up || !down) continue;
    const double g = (up->mean_V - down->mean_V) / (2.0 * K);
    const double v_up = up->var_V2 / (4.0 * K * K), v_down = down->var_V2 / (4.0 * K * K);
    const double var = v_up + v_down + g * g * var_K / (K * K);
    // Welch-Satterthwaite over the two biases (K's term known: the slopes' many samples).
    const double denominator = v_up * v_up / up->dof + v_down * v_down / down->dof;
    const double dof = denominator > 0.0 ? var * var / denominator : kInfinity;
    c.g_sensitivity_dps_per_g[std::size_t(u)] =
        std::isfinite(dof)
            ? t_estimate(g, std::sqrt(var), dof,
                         "the mountings' bias standard errors, Welch-Satterthwaite dof")
            : normal_estimate(g, std::sqrt(var), "the mountings' bias standard errors");
  }
}

}  // namespace

std::vector<ChannelMisalignment> fit_misalignment(const std::vector<Mounting>& mountings,
                                                  const std::vector<GyroChannel>& channels) {
  check_channels(channels);
  check_mountings(mountings, channels);
  check_span(mountings);
  std::vector<ChannelMisalignment> out;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    ChannelMisalignment c;
    c.name = channels[i].name;
    c.own_axis = channels[i].own_axis;
    // Weighted least squares, slope_m = s . u_m with weight 1 / se_m^2: Cov s = (A'WA)^-1,
    // the slopes' standard errors taken as known (no rescaling by the residuals' chi-square,
    // which six mountings would give with 3 dof).
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (const auto& m : mountings) {
      const ChannelLine& l = m.channels[i];
      const double w = 1.0 / (l.slope_std_error_V_per_dps * l.slope_std_error_V_per_dps);
      normal += w * m.table_axis * m.table_axis.transpose();
      rhs += w * l.slope_V_per_dps * m.table_axis;
    }
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal);
    c.sensitivity_V_per_dps = ldlt.solve(rhs);
    c.covariance = ldlt.solve(Eigen::Matrix3d::Identity());
    for (const auto& m : mountings) {
      const ChannelLine& l = m.channels[i];
      const double r = l.slope_V_per_dps - c.sensitivity_V_per_dps.dot(m.table_axis);
      c.chi_square += r * r / (l.slope_std_error_V_per_dps * l.slope_std_error_V_per_dps);
    }
    c.dof = static_cast<int>(mountings.size()) - 3;
    const double K = c.sensitivity_V_per_dps(c.own_axis);
    if (!(std::abs(K) > 0.0)) {
      throw core::InputError(fail("channel " + c.name + " has no sensitivity along its own axis " +
                                  kAxisNames[c.own_axis]));
    }
    c.scale_V_per_dps = normal_estimate(K, std::sqrt(c.covariance(c.own_axis, c.own_axis)), kHow);
    fill_ratios(c);
    fill_g_sensitivity(c, mountings, i);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace gyrorig::calib
