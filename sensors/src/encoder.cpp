#include "gyrorig/sensors/encoder.hpp"

#include <algorithm>
#include <cmath>

#include "gyrorig/core/units.hpp"
#include "validation.hpp"

namespace gyrorig::sensors {

namespace {

constexpr double kRadPerArcsec = core::kRadPerDeg / 3600.0;

}  // namespace

Encoder::Encoder(const EncoderSpec& spec) : spec_(spec) { detail::validate_encoder(spec); }

double Encoder::count_step_rad() const {
  return core::kTwoPi / static_cast<double>(counts_per_rev());
}

double Encoder::head_step_rad() const {
  return core::kTwoPi / (4.0 * static_cast<double>(spec_.lines_per_rev));
}

double Encoder::apparent_angle_rad(double theta_rad, int head) const {
  const double phi = theta_rad - spec_.index_angle_deg * core::kRadPerDeg;
  const double sign = head == 0 ? 1.0 : -1.0;
  const double ecc = sign * spec_.eccentricity_arcsec * kRadPerArcsec *
                     std::sin(phi + spec_.eccentricity_phase_deg * core::kRadPerDeg);
  const double lines_phase = static_cast<double>(spec_.lines_per_rev) * phi;
  const double interp =
      spec_.interpolation_error_arcsec * kRadPerArcsec *
      std::sin(head == 0 ? lines_phase
                         : lines_phase + static_cast<double>(spec_.lines_per_rev) * core::kPi);
  return phi + ecc + interp;
}

std::int64_t Encoder::head_count(double apparent_rad, int head) const {
  // Head 1's counter was zeroed half a count on (assumed: the heads' quarter-line edges
  // interleave), so the sum of the two floors is floor(2 x): half a head count resolved.
  const double x = apparent_rad / head_step_rad() + (head == 0 ? 0.0 : 0.5);
  return static_cast<std::int64_t>(std::floor(x));
}

std::int64_t Encoder::count_at(double theta_rad) const {
  std::int64_t sum = 0;
  for (int h = 0; h < spec_.read_heads; ++h) sum += head_count(apparent_angle_rad(theta_rad, h), h);
  return sum;
}

std::int64_t Encoder::ideal_count(double theta_rad) const {
  const double phi = theta_rad - spec_.index_angle_deg * core::kRadPerDeg;
  return static_cast<std::int64_t>(std::floor(phi / count_step_rad()));
}

EncoderSamples Encoder::record(const Eigen::VectorXd& theta_rad, const DataLogger& logger,
                               double internal_rate_Hz, Eigen::Index n_samples) const {
  const Eigen::Index n_int = theta_rad.size();
  // The decoder follows the pattern by at most limit per internal step; what passes faster
  // is lost for good (missed[k]: the angle lost up to sample k), so when the limit is never
  // reached missed stays exactly 0 and the count is the floor of the apparent angle.
  const double lines = static_cast<double>(spec_.lines_per_rev);
  const double limit = core::kTwoPi * spec_.max_count_frequency_Hz / lines / internal_rate_Hz;
  Eigen::VectorXd missed = Eigen::VectorXd::Zero(n_int);
  EncoderSamples out;
  double previous = n_int > 0 ? apparent_angle_rad(theta_rad[0]) : 0.0;
  for (Eigen::Index k = 1; k < n_int; ++k) {
    const double now = apparent_angle_rad(theta_rad[k]);
    const double step = now - previous;
    const double followed = std::clamp(step, -limit, limit);
    missed[k] = missed[k - 1] + (step - followed);
    out.peak_line_frequency_Hz = std::max(out.peak_line_frequency_Hz,
                                          std::abs(step) * internal_rate_Hz * lines / core::kTwoPi);
    previous = now;
  }
  // A second head's pattern passes as fast (its eccentricity aside), so head 0's losses
  // stand for both: each loses the same angle, heads x as many of the summed counts.
  const double q = count_step_rad();
  out.counts.resize(static_cast<std::size_t>(n_samples));
  out.overspeed.resize(static_cast<std::size_t>(n_samples));
  double missed_before = 0.0;
  for (Eigen::Index n = 0; n < n_samples; ++n) {
    const double pos = (logger.true_time_s(n, 0) - spec_.latency_s) * internal_rate_Hz;
    const double theta = sample_between(theta_rad, pos);
    const auto k =
        std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::floor(pos)), 0, n_int - 1);
    const double m = missed[k];
    const auto i = static_cast<std::size_t>(n);
    std::int64_t count = 0;
    for (int h = 0; h < spec_.read_heads; ++h)
      count += head_count(apparent_angle_rad(theta, h) - m, h);
    out.counts[i] = count;
    out.overspeed[i] = m != missed_before ? 1 : 0;
    missed_before = m;
  }
  if (n_int > 0) out.missed_counts = std::llround(missed[n_int - 1] / q);
  return out;
}

}  // namespace gyrorig::sensors
