#include <cmath>
#include <stdexcept>
#include <string>

#include "gyrorig/sim/rig_model.hpp"
#include "hermite.hpp"
#include "trace_rows.hpp"

namespace gyrorig::sim {

TruthTrace resample(const TruthTrace& trace, double rate_Hz) {
  if (!(rate_Hz > 0.0) || !(rate_Hz <= trace.rate_Hz * (1.0 + 1e-12))) {
    throw std::invalid_argument("resample: rate " + std::to_string(rate_Hz) +
                                " Hz must be > 0 and at most the trace's " +
                                std::to_string(trace.rate_Hz) + " Hz");
  }
  TruthTrace out;
  out.rate_Hz = rate_Hz;
  out.release_t_s = trace.release_t_s;
  out.stop_t_s = trace.stop_t_s;
  out.stopped_by_amplitude = trace.stopped_by_amplitude;
  out.imu_geometry = trace.imu_geometry;
  out.imu_on_pendulum = trace.imu_on_pendulum;
  if (trace.size() == 0) return out;
  const double t_last = trace.t_s.back();
  const auto n = static_cast<std::size_t>(std::floor(t_last * rate_Hz + 1e-9)) + 1;
  const double ratio = trace.rate_Hz / rate_Hz;  // source samples per output sample
  reserve_rows(out, n);
  auto knot = [&](std::size_t i) {
    return Knot{trace.t_s[i], trace.theta_rad[i], trace.omega_rad_s[i], trace.alpha_rad_s2[i]};
  };
  auto push = [&](double t, std::size_t i) {
    out.t_s.push_back(t);
    out.theta_rad.push_back(trace.theta_rad[i]);
    out.omega_rad_s.push_back(trace.omega_rad_s[i]);
    out.alpha_rad_s2.push_back(trace.alpha_rad_s2[i]);
    out.imu_w_I_rad_s.push_back(trace.imu_w_I_rad_s[i]);
    out.imu_f_I_m_s2.push_back(trace.imu_f_I_m_s2[i]);
  };
  for (std::size_t j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) / rate_Hz;
    const double x = static_cast<double>(j) * ratio;
    const double xr = std::round(x);
    if (std::abs(x - xr) < 1e-9 * std::max(1.0, x) && xr < static_cast<double>(trace.size())) {
      push(t, static_cast<std::size_t>(xr));  // coincident: exact copy
      continue;
    }
    if (!trace.imu_on_pendulum) {
      throw std::invalid_argument("resample: the rate table's truth is resampled only at rates " +
                                  std::string("that divide its own ") +
                                  std::to_string(trace.rate_Hz) + " Hz");
    }
    std::size_t i = std::min(static_cast<std::size_t>(x), trace.size() - 2);
    if (t < trace.release_t_s) {
      push(t, i);  // held at the stopper: every rest sample is the same state
      continue;
    }
    // The acceleration jumps at the release: never interpolate across it, use the first
    // interval after it (a fraction of a sample of smooth extrapolation).
    if (trace.t_s[i] < trace.release_t_s && i + 2 < trace.size()) ++i;
    push_row(out, t, hermite5(knot(i), knot(i + 1), t));
  }
  return out;
}

}  // namespace gyrorig::sim
