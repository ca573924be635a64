#pragma once
// The noise processes of the sensors, in their discrete-time forms (docs/sensors.md):
// white noise sigma = N sqrt(fs); bias instability as a bank of first-order Gauss-Markov
// processes whose sum has the flicker (1/f) spectrum B^2 / (2 pi f) over a band of correlation
// times; rate random walk as a sum of independent increments of variance K^2 dt.
#include <Eigen/Core>
#include <vector>

#include "gyrorig/core/random.hpp"

namespace gyrorig::sensors {

// x[i] += N sqrt(rate_Hz) * normal(): white noise of (two-sided) density N sampled at rate_Hz.
void add_white_noise(Eigen::Ref<Eigen::VectorXd> x, double density_per_rtHz, double rate_Hz,
                     core::RandomStream& stream);

// Gauss-Markov processes x' = -x / tau + w whose sum approximates flicker noise of
// coefficient B between the correlation times tau_min and tau_max: two processes per decade,
// log-spaced, each with steady-state variance B^2 ln(r) / pi (r: ratio of neighbouring taus).
struct FlickerBank {
  std::vector<double> tau_s;
  std::vector<double> sigma;  // steady-state standard deviation of each process
};
FlickerBank flicker_bank(double bias_instability, double tau_min_s, double tau_max_s);

// Closed-form Allan variance of the bank's sum at averaging time tau_s (docs/sensors.md).
double flicker_bank_allan_variance(const FlickerBank& bank, double tau_s);

// The step of the slow terms (bias instability, rate random walk) in internal samples: they
// have no power at the internal rate, so they run on a coarser grid of at most 10 ms and at
// most tau_min / 10, and are interpolated linearly onto the internal grid.
int slow_noise_decimation(double rate_Hz, double tau_min_s);

// The sum of the bank's processes (each started in its steady state) and a rate random walk
// (started at 0), n samples at rate_Hz. Either part may be zero (its stream is not drawn).
Eigen::VectorXd slow_bias(const FlickerBank& bank, double random_walk_per_rts, double rate_Hz,
                          Eigen::Index n, int decimation, core::RandomStream& bias_stream,
                          core::RandomStream& walk_stream);

}  // namespace gyrorig::sensors
