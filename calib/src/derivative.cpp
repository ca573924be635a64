#include "gyrorig/calib/derivative.hpp"

#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {

Eigen::VectorXd differentiate(const Eigen::Ref<const Eigen::VectorXd>& x, double sample_rate_Hz) {
  const Eigen::Index n = x.size();
  if (n < 3) throw core::InputError("cannot differentiate fewer than 3 samples");
  if (!(sample_rate_Hz > 0.0)) throw core::InputError("sample rate must be positive");
  Eigen::VectorXd d(n);
  const double half_fs = 0.5 * sample_rate_Hz;
  d.segment(1, n - 2) = (x.tail(n - 2) - x.head(n - 2)) * half_fs;
  if (n >= 5) {
    // Fourth order inside: the gain at w is (8 sin(wh) - sin(2wh)) / (6 wh), 1 - (wh)^4 / 30,
    // where the three-point difference's sin(wh) / (wh) = 1 - (wh)^2 / 6 would bias the rate
    // (and so Kc) by 8e-5 at the pendulum's 0.7 Hz.
    const double twelfth_fs = sample_rate_Hz / 12.0;
    d.segment(2, n - 4) = (8.0 * (x.segment(3, n - 4) - x.segment(1, n - 4)) -
                           (x.segment(4, n - 4) - x.segment(0, n - 4))) *
                          twelfth_fs;
  }
  d(0) = (-3.0 * x(0) + 4.0 * x(1) - x(2)) * half_fs;
  d(n - 1) = (3.0 * x(n - 1) - 4.0 * x(n - 2) + x(n - 3)) * half_fs;
  return d;
}

}  // namespace gyrorig::calib
