#pragma once
// calibrate()'s steps run one by one on a synthetic recording, up to the aligned first gyro,
// for the tests of the later steps.
#include <Eigen/Core>
#include <cmath>

#include "calib_synthetic.hpp"
#include "gyro_alignment.hpp"
#include "measurement_noise.hpp"
#include "reference_signals.hpp"
#include "rest_periods.hpp"
#include "swing_detection.hpp"

namespace gyrorig::calib::test {

// No noise, no quantization, an exact static table: what is left of any estimator's error
// is the discretization (the central difference, the trapezoid rule).
inline SyntheticSpec noiseless_spec() {
  SyntheticSpec s;
  s.pot_noise_V = 0.0;
  s.static_trial_noise_V = 0.0;
  s.lsb_V = 0.0;
  for (auto& g : s.gyros) g.noise_V = 0.0;
  return s;
}

struct Steps {
  Synthetic syn;
  CalibrationOptions options;
  double fs_Hz = 0.0;
  ReferenceSignals ref;
  RestSamples rest;
  Swing swing;
  PendulumFit pendulum;
  Eigen::VectorXd omega_swing;
  AlignedGyro gyro;
  double zero_bias_V = 0.0;  // the truth's, so a test sees its own step's error only
};

inline Steps run_steps(const SyntheticSpec& spec, std::uint64_t seed,
                       const CalibrationOptions& options = {}) {
  Steps s;
  s.syn = make_synthetic(spec, seed);
  s.options = options;
  const CalibrationInput& in = s.syn.input;
  s.fs_Hz = uniform_sample_rate_Hz(in.t_s);
  s.ref = reference_signals(in, options, s.fs_Hz);
  s.rest = rest_samples(in, s.ref.omega_dps, s.ref.kernel_half, options.min_rate_dps);
  s.swing = detect_swing(s.ref.omega_dps, s.rest.at_rest, s.ref.kernel_half, s.fs_Hz,
                         options.min_rate_dps);
  s.pendulum = fit_pendulum({in.t_s, s.ref.angle_deg, s.ref.angle_filtered_deg, s.ref.omega_dps},
                            s.swing, s.rest, in.release_t_s);
  s.omega_swing = s.ref.omega_dps.segment(s.swing.begin, s.swing.end - s.swing.begin);
  s.gyro = align_gyro(in.gyros.at(0).V, s.ref.zplp, s.ref.omega_dps, s.swing, options);
  s.zero_bias_V = spec.gyros.at(0).zb_V;
  return s;
}

}  // namespace gyrorig::calib::test
