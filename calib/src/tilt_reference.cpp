#include "gyrorig/calib/tilt_reference.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {

namespace {

using core::InputError;
using core::Where;
constexpr const char* kAxes = "xyz";

// The standard error of a face's mean: the scatter over its samples, and, when the noise
// is small against the ADC step, the undithered mean's bias (lsb / pi) exp(-2 pi^2 s^2 / lsb^2)
// (as for the zero-rate output, docs/calibrate.md step 5).
double mean_std_error(double std_V, double n, double lsb_V) {
  const double white = n > 0.0 ? std_V / std::sqrt(n) : std_V;
  if (!(lsb_V > 0.0)) return white;
  const double r = std_V / lsb_V;
  return std::hypot(white, lsb_V / core::kPi * std::exp(-2.0 * core::kPi * core::kPi * r * r));
}

struct Calibration {
  Eigen::Vector2d zero_V;
  Eigen::Matrix2d S;  // S(i, j): volts of tilt axis i per g along tilt axis j
};

// face[j][s]: the row of the face with gravity along +axis j (s = 0) or -axis j; v[row][col].
// Each axis' zero comes from its own two faces only: there a placement error d turns 1 g
// into cos d (second order), while on the faces where the axis lies level it reads g sin d
// (first order), which averaged four faces put into the zero and so into the slope (the
// zero of the axis along gravity at theta = 0 moves the slope by its error in g).
Calibration calibrate_axes(const std::vector<std::vector<double>>& v,
                           const std::array<std::array<int, 2>, 2>& face,
                           const std::array<int, 2>& col) {
  Calibration c;
  for (int i = 0; i < 2; ++i) {
    const auto at = [&](int r) {
      return v[static_cast<std::size_t>(r)][static_cast<std::size_t>(col[i])];
    };
    for (int j = 0; j < 2; ++j) c.S(i, j) = 0.5 * (at(face[j][0]) - at(face[j][1]));
    c.zero_V(i) = 0.5 * (at(face[i][0]) + at(face[i][1]));
  }
  return c;
}

std::vector<double> angles_rad(const AccelHolds& h, const Calibration& c, int handedness,
                               std::vector<double>* g_in_plane) {
  const Eigen::Matrix2d inv = c.S.inverse();
  std::vector<double> out;
  for (const auto& v : h.V) {
    const Eigen::Vector2d f = inv * (Eigen::Vector2d(v[0], v[1]) - c.zero_V);
    out.push_back(handedness * std::atan2(f(1), f(0)));
    if (g_in_plane) g_in_plane->push_back(f.norm());
  }
  // Unwrapped about the first hold: a swing plane's holds span far less than a turn.
  for (double& a : out) a = out[0] + std::remainder(a - out[0], 2.0 * core::kPi);
  return out;
}

void check_finite(double v, const std::string& file, int line, const std::string& column) {
  if (!std::isfinite(v)) throw InputError(Where{file, line, column}, "is not a finite number");
}

// Each tilt column's place in the six-position table and the rows of its two faces.
std::pair<std::array<int, 2>, std::array<std::array<int, 2>, 2>> locate(
    const AccelHolds& holds, const SixPositionTable& six) {
  std::array<int, 2> col{};
  for (int i = 0; i < 2; ++i) {
    const auto it = std::find(six.columns.begin(), six.columns.end(), holds.columns[i]);
    if (it == six.columns.end()) {
      throw InputError(Where{six.where, 1, holds.columns[i]},
                       "missing: the pre-calibration of every accelerometer column of " +
                           holds.where + " is needed");
    }
    col[i] = static_cast<int>(it - six.columns.begin());
  }
  std::array<std::array<int, 2>, 2> face{};
  for (int j = 0; j < 2; ++j) {
    for (int s = 0; s < 2; ++s) {
      const std::string name = std::string(s == 0 ? "+" : "-") + kAxes[holds.axis[j]];
      const auto it = std::find(six.position.begin(), six.position.end(), name);
      if (it == six.position.end()) {
        throw InputError(Where{six.where, 0, "position"},
                         "no face " + name +
                             ": the pre-calibration needs +1 g and -1 g along "
                             "both axes of the swing plane");
      }
      face[j][s] = static_cast<int>(it - six.position.begin());
    }
  }
  return {col, face};
}

// Every face's mean moved by its standard error, one at a time: the angles move together.
Eigen::MatrixXd systematic(const AccelHolds& holds, const SixPositionTable& six,
                           const std::array<int, 2>& col,
                           const std::array<std::array<int, 2>, 2>& face, int handedness,
                           const std::vector<double>& a, double lsb_V) {
  std::vector<Eigen::VectorXd> cols;
  for (int j = 0; j < 2; ++j) {
    for (int s = 0; s < 2; ++s) {
      const auto row = static_cast<std::size_t>(face[j][s]);
      for (int i = 0; i < 2; ++i) {
        const auto c = static_cast<std::size_t>(col[i]);
        const double tau = c < six.tau_samples.size() ? std::max(1.0, six.tau_samples[c]) : 1.0;
        const double sd = mean_std_error(six.std_V.empty() ? 0.0 : six.std_V[row][c],
                                         six.samples.empty() ? 0.0 : six.samples[row] / tau, lsb_V);
        if (!(sd > 0.0)) continue;
        auto v = six.V;
        v[row][c] += sd;
        const std::vector<double> moved =
            angles_rad(holds, calibrate_axes(v, face, col), handedness, nullptr);
        Eigen::VectorXd d(static_cast<Eigen::Index>(a.size()));
        for (std::size_t r = 0; r < a.size(); ++r)
          d(static_cast<Eigen::Index>(r)) = (moved[r] - a[r]) * core::kDegPerRad;
        cols.push_back(d.array() - d.mean());  // a common shift is the offset's, not the slope's
      }
    }
  }
  Eigen::MatrixXd out;
  out.resize(static_cast<Eigen::Index>(a.size()), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = cols[k];
  return out;
}

}  // namespace

int tilt_handedness(int a, int b, int pivot_axis, int pivot_sign) {
  // e_a x e_b = eps(a, b, c) e_c with c the remaining axis.
  const int c = 3 - a - b;
  const int eps = ((b - a + 3) % 3 == 1) ? 1 : -1;
  if (c != pivot_axis) return 0;
  return -eps * pivot_sign;
}

TiltReference tilt_reference(const AccelHolds& holds, const SixPositionTable& six, int handedness,
                             const std::vector<double>& set_angle_deg, double lsb_V) {
  if (handedness != 1 && handedness != -1) {
    throw InputError(Where{holds.where, 0, holds.columns[0]},
                     "the accelerometer's columns do not span the swing plane of the calibrated "
                     "gyro's pivot axis");
  }
  const auto [col, face] = locate(holds, six);
  for (std::size_t r = 0; r < six.V.size(); ++r) {
    for (int i = 0; i < 2; ++i) {
      check_finite(six.V[r][static_cast<std::size_t>(col[i])], six.where, six.line[r],
                   holds.columns[i]);
    }
  }
  for (std::size_t r = 0; r < holds.V.size(); ++r) {
    for (int i = 0; i < 2; ++i)
      check_finite(holds.V[r][i], holds.where, holds.line[r], holds.columns[i]);
  }
  const Calibration cal = calibrate_axes(six.V, face, col);
  if (!(std::abs(cal.S.determinant()) > 1e-12)) {
    throw InputError(
        Where{six.where, 0, holds.columns[0]},
        "the faces give a singular sensitivity: the board was not turned between them");
  }
  TiltReference t;
  const std::vector<double> a = angles_rad(holds, cal, handedness, &t.in_plane_g);
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (!(t.in_plane_g[r] >= kMinInPlaneG)) {
      throw InputError(Where{holds.where, holds.line[r], holds.columns[0]},
                       "the two accelerometer axes read " +
                           std::to_string(t.in_plane_g[r]).substr(0, 5) +
                           " g of gravity (less than 0.5 g): not a static hold, or not the swing "
                           "plane's axes");
    }
  }
  // The zero where the set angles have theirs: the mounting's angle on the arm drops out.
  double mean_a = 0.0, mean_set = 0.0;
  for (std::size_t r = 0; r < a.size(); ++r) {
    mean_a += a[r] * core::kDegPerRad;
    mean_set += set_angle_deg[r];
  }
  mean_a /= static_cast<double>(a.size());
  mean_set /= static_cast<double>(a.size());
  t.angle_offset_deg = mean_a - mean_set;
  for (double r : a) t.angle_deg.push_back(r * core::kDegPerRad - t.angle_offset_deg);
  double ss = 0.0;
  for (std::size_t r = 0; r < a.size(); ++r) ss += std::pow(t.angle_deg[r] - set_angle_deg[r], 2);
  t.minus_protractor_std_deg =
      a.size() > 1 ? std::sqrt(ss / static_cast<double>(a.size() - 1)) : 0.0;
  t.zero_g_V = {cal.zero_V(0), cal.zero_V(1)};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto c = static_cast<std::size_t>(col[i]);
    if (c < six.tau_samples.size())
      t.noise_correlation_samples[i] = std::max(1.0, six.tau_samples[c]);
  }
  t.sensitivity_V_per_g = cal.S;
  t.scale_mismatch_pct = 100.0 * (cal.S(1, 1) / cal.S(0, 0) - 1.0);

  // Per hold: d(angle)/dV of each axis by the in-plane gradient, times the hold's scatter.
  // (The hold's count of samples is not in the file: this is the scatter of one sample.)
  const Eigen::Matrix2d inv = cal.S.inverse();
  for (std::size_t r = 0; r < a.size(); ++r) {
    const Eigen::Vector2d f = inv * (Eigen::Vector2d(holds.V[r][0], holds.V[r][1]) - cal.zero_V);
    const Eigen::RowVector2d dphi_df(-f(1) / f.squaredNorm(), f(0) / f.squaredNorm());
    const Eigen::RowVector2d dphi_dV = dphi_df * inv;
    const double s0 = holds.std_V.empty() ? 0.0 : holds.std_V[r][0];
    const double s1 = holds.std_V.empty() ? 0.0 : holds.std_V[r][1];
    t.angle_std_deg.push_back(core::kDegPerRad * std::hypot(dphi_dV(0) * s0, dphi_dV(1) * s1));
  }

  t.systematic_deg = systematic(holds, six, col, face, handedness, a, lsb_V);
  return t;
}

}  // namespace gyrorig::calib
