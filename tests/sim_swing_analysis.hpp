#pragma once
// Measuring a simulated swing the way a lab would, independently of sim/'s own code: zero
// crossings of theta (linear interpolation, exact to O(h^3) there since theta'' ~ 0 at the
// crossing) and turning points (omega's zero crossing, then theta by its Taylor series from
// the nearest sample with the trace's omega and alpha).
#include <cmath>
#include <vector>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sim/rig_model.hpp"

namespace gyrorig::sim::testing {

using core::kPi;
constexpr double kDeg = kPi / 180.0;

// Times at which theta crosses `level` going down (theta decreasing), after t_from.
inline std::vector<double> down_crossings(const TruthTrace& tr, double level, double t_from = 0.0) {
  std::vector<double> out;
  for (std::size_t k = 1; k < tr.size(); ++k) {
    const double a = tr.theta_rad[k - 1] - level, b = tr.theta_rad[k] - level;
    if (tr.t_s[k - 1] >= t_from && a > 0.0 && b <= 0.0) {
      out.push_back(tr.t_s[k - 1] + (tr.t_s[k] - tr.t_s[k - 1]) * a / (a - b));
    }
  }
  return out;
}

// Mean period from the first to the last down-crossing.
inline double mean_period(const TruthTrace& tr, double level, double t_from = 0.0) {
  const auto z = down_crossings(tr, level, t_from);
  if (z.size() < 2) return 0.0;
  return (z.back() - z.front()) / static_cast<double>(z.size() - 1);
}

struct Peak {
  double t_s;
  double theta_rad;
};

// Turning points after the release (the release itself excluded).
inline std::vector<Peak> turning_points(const TruthTrace& tr) {
  std::vector<Peak> out;
  for (std::size_t k = 1; k < tr.size(); ++k) {
    if (tr.t_s[k - 1] <= tr.release_t_s) continue;
    const double w0 = tr.omega_rad_s[k - 1], w1 = tr.omega_rad_s[k];
    if (!(w0 * w1 < 0.0 || (w1 == 0.0 && w0 != 0.0))) continue;
    const double tz = tr.t_s[k - 1] + (tr.t_s[k] - tr.t_s[k - 1]) * w0 / (w0 - w1);
    const std::size_t n = (tz - tr.t_s[k - 1] < tr.t_s[k] - tz) ? k - 1 : k;
    const double d = tz - tr.t_s[n];
    out.push_back({tz, tr.theta_rad[n] + tr.omega_rad_s[n] * d + 0.5 * tr.alpha_rad_s2[n] * d * d});
  }
  return out;
}

// The turning points on one side of `rest` (the maxima when positive), as amplitudes.
inline std::vector<double> amplitudes(const TruthTrace& tr, double rest, bool positive) {
  std::vector<double> out;
  for (const Peak& p : turning_points(tr)) {
    const double a = p.theta_rad - rest;
    if ((a > 0.0) == positive) out.push_back(std::abs(a));
  }
  return out;
}

// Least-squares slope of y against its index.
inline double slope_per_index(const std::vector<double>& y) {
  const double n = static_cast<double>(y.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double x = static_cast<double>(i);
    sx += x;
    sy += y[i];
    sxx += x * x;
    sxy += x * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace gyrorig::sim::testing
