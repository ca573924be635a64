#include "input_checks.hpp"

#include <cmath>
#include <vector>

#include "gyrorig/calib/stats.hpp"
#include "gyrorig/core/error.hpp"
#include "message_format.hpp"

namespace gyrorig::calib {

using Eigen::Index;
using Eigen::VectorXd;

void require_finite(const VectorXd& x, const std::string& what) {
  for (Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) {
      throw core::InputError(what + " sample " + std::to_string(i) + " is not a number");
    }
  }
}

void check_input(const CalibrationInput& in, const CalibrationOptions& opt) {
  const Index n = in.t_s.size();
  if (in.pot_V.size() != n) throw core::InputError("the pot signal and the time differ in length");
  if (in.gyros.empty()) throw core::InputError("no gyro channel to calibrate");
  for (const auto& g : in.gyros) {
    if (g.V.size() != n)
      throw core::InputError("gyro '" + g.name + "' and the time differ in length");
    if (g.pivot_axis_sign != 1 && g.pivot_axis_sign != -1) {
      throw core::InputError("gyro '" + g.name + "': pivot_axis_sign must be +1 or -1");
    }
  }
  if (!(opt.min_rate_dps > 0.0)) throw core::InputError("the rate threshold must be positive");
  if (opt.bootstrap_replicates < 20) {
    throw core::InputError("at least 20 bootstrap replicates are needed for an uncertainty");
  }
  require_finite(in.t_s, "time");
  require_finite(in.pot_V, "pot");
  for (const auto& g : in.gyros) require_finite(g.V, "gyro '" + g.name + "'");
}

void check_gyro_varies(const GyroSignal& g) {
  if (g.V.maxCoeff() - g.V.minCoeff() <= 0.0) {
    throw core::InputError("gyro '" + g.name + "' is constant over the whole recording (" +
                           num(g.V(0), "%.4f") +
                           " V): is it connected, and is it the right column?");
  }
}

double uniform_sample_rate_Hz(const Eigen::Ref<const VectorXd>& t) {
  const Index n = t.size();
  if (n < 3) throw core::InputError("the recording holds fewer than 3 samples");
  std::vector<double> dt(static_cast<std::size_t>(n - 1));
  for (Index i = 1; i < n; ++i) {
    const double d = t(i) - t(i - 1);
    if (!(d > 0.0)) {
      throw core::InputError("time does not increase at sample " + std::to_string(i) + " (" +
                             num(t(i - 1), "%.6f") + " s then " + num(t(i), "%.6f") +
                             " s); the logger's time stamps must increase");
    }
    dt[static_cast<std::size_t>(i - 1)] = d;
  }
  const double med = quantile_of(dt, 0.5);
  for (Index i = 1; i < n; ++i) {
    const double d = dt[static_cast<std::size_t>(i - 1)];
    if (std::abs(d - med) > 0.05 * med) {
      throw core::InputError("time step before sample " + std::to_string(i) +
                             " (t = " + num(t(i), "%.6f") + " s) is " + num(d, "%.6g") +
                             " s against a median of " + num(med, "%.6g") +
                             " s: a gap or jitter; the filters need a uniform sample clock");
    }
  }
  return static_cast<double>(n - 1) / (t(n - 1) - t(0));
}

}  // namespace gyrorig::calib
