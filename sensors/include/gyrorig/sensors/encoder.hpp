#pragma once
// The incremental optical encoder on the pivot (EncoderSpec, suite_spec.hpp) and its x4
// decoder, latched by the logger at its tick. Discrete forms and why: docs/sensors.md,
// "Encoder". Deterministic: no random term (its errors are the disc's and the mounting's).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "gyrorig/sensors/data_logger.hpp"
#include "gyrorig/sensors/suite_spec.hpp"

namespace gyrorig::sensors {

// What the counter showed at each logger sample, and the truth of what it missed.
struct EncoderSamples {
  std::vector<std::int64_t> counts;  // the latched count, one per logger sample
  // 1 where the decoder missed counts since the previous sample (its overspeed flag), else 0.
  std::vector<std::uint8_t> overspeed;
  // Truth, for truth.json: the net counts lost (positive: the count lags a rising angle), and
  // the fastest line frequency the disc passed the module at.
  std::int64_t missed_counts = 0;
  double peak_line_frequency_Hz = 0.0;
};

class Encoder {
 public:
  explicit Encoder(const EncoderSpec& spec);  // validates: core::InputError "encoder.KEY: ..."

  const EncoderSpec& spec() const { return spec_; }
  // Of the heads' summed count: 4 lines x heads.
  std::int64_t counts_per_rev() const {
    return 4 * static_cast<std::int64_t>(spec_.lines_per_rev) * spec_.read_heads;
  }
  double count_step_rad() const;  // 2 pi / counts_per_rev: the angle of one summed count
  double head_step_rad() const;   // 2 pi / (4 lines): one head's count

  // phi = theta - index angle, plus eccentricity A sin(phi + phase) and interpolation error
  // B sin(lines phi): where the disc's pattern shows the shaft to be under head 0, in radians.
  // Head 1 (read_heads 2) sits half a turn on, where the eccentricity is -A sin(phi + phase)
  // and the lines' error B sin(lines (phi + pi)).
  double apparent_angle_rad(double theta_rad, int head = 0) const;
  // The sum over the heads of floor(apparent angle / head step): the count of a decoder that
  // kept up.
  std::int64_t count_at(double theta_rad) const;
  // Every error off: floor((theta - index) / count step).
  std::int64_t ideal_count(double theta_rad) const;

  // theta at the internal rate through the decoder (which loses what passes faster than
  // max_count_frequency_Hz), latched at the logger's slot-0 instants less the latency
  // (cubic interpolation between internal samples): n_samples counts and flags.
  EncoderSamples record(const Eigen::VectorXd& theta_rad, const DataLogger& logger,
                        double internal_rate_Hz, Eigen::Index n_samples) const;

 private:
  std::int64_t head_count(double apparent_rad, int head) const;

  EncoderSpec spec_;
};

}  // namespace gyrorig::sensors
