#include "gyrorig/core/second_order.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::core {

namespace {

// sin(z) / z and sinh(z) / z, accurate through z = 0 (their series to z^4 below 1e-3).
double sinc(double z) {
  return std::abs(z) < 1e-3 ? 1.0 - z * z / 6.0 + z * z * z * z / 120.0 : std::sin(z) / z;
}
double sinhc(double z) {
  return std::abs(z) < 1e-3 ? 1.0 + z * z / 6.0 + z * z * z * z / 120.0 : std::sinh(z) / z;
}

}  // namespace

SecondOrderModel::SecondOrderModel(double omega_n_rad_s, double zeta, double theta0_rad,
                                   double rest_rad)
    : omega_n_(omega_n_rad_s), zeta_(zeta), x0_(theta0_rad - rest_rad), rest_(rest_rad) {
  if (!(omega_n_rad_s > 0.0) || !std::isfinite(omega_n_rad_s)) {
    throw InputError("second-order model: omega_n must be finite and > 0, got " +
                     std::to_string(omega_n_rad_s));
  }
  if (!(zeta >= 0.0) || !std::isfinite(zeta)) {
    throw InputError("second-order model: zeta must be finite and >= 0, got " +
                     std::to_string(zeta));
  }
  if (!std::isfinite(theta0_rad) || !std::isfinite(rest_rad)) {
    throw InputError("second-order model: angles must be finite");
  }
}

double SecondOrderModel::damped_omega_rad_s() const {
  return underdamped() ? omega_n_ * std::sqrt(1.0 - zeta_ * zeta_) : 0.0;
}

double SecondOrderModel::damped_period_s() const {
  return underdamped() ? 2.0 * kPi / damped_omega_rad_s() : std::numeric_limits<double>::infinity();
}

PendulumState SecondOrderModel::at(double t) const {
  // The Laplace solution for x = theta - rest with x(0) = x0, x'(0) = 0, sigma = zeta wn:
  //   X(s) = x0 (s + 2 sigma) / (s^2 + 2 sigma s + wn^2), so with wd = wn sqrt(1 - zeta^2)
  //   x   = x0 e^(-sigma t) (cos wd t + sigma t sinc(wd t))
  //   x'  = -x0 wn^2 t e^(-sigma t) sinc(wd t)
  //   x'' = x0 wn^2 e^(-sigma t) (sigma t sinc(wd t) - cos wd t).
  // Written with sinc, the same lines hold at critical damping (wd = 0) and, with cos, sinc
  // becoming cosh, sinhc of g = wn sqrt(zeta^2 - 1), when overdamped.
  const double wn2 = omega_n_ * omega_n_;
  const double sigma = zeta_ * omega_n_;
  double c = 0.0, sc = 0.0, e = 0.0;  // cos-like, t * sinc-like, decay, all at t
  if (zeta_ <= 1.0) {
    const double wd = omega_n_ * std::sqrt(1.0 - zeta_ * zeta_);
    e = std::exp(-sigma * t);
    c = std::cos(wd * t);
    sc = t * sinc(wd * t);
  } else {
    // e^(-sigma t) cosh(g t) overflows term by term for long t: fold the decay in.
    const double g = omega_n_ * std::sqrt(zeta_ * zeta_ - 1.0);
    e = 1.0;
    const double slow = std::exp((g - sigma) * t), fast = std::exp(-(g + sigma) * t);
    c = 0.5 * (slow + fast);
    sc = g * t < 1e-3 ? t * sinhc(g * t) * std::exp(-sigma * t) : 0.5 * (slow - fast) / g;
  }
  PendulumState s{};
  s.theta_rad = rest_ + x0_ * e * (c + sigma * sc);
  s.omega_rad_s = -x0_ * wn2 * e * sc;
  s.alpha_rad_s2 = x0_ * wn2 * e * (sigma * sc - c);
  return s;
}

}  // namespace gyrorig::core
