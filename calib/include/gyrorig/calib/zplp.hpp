#pragma once
// Step 4: the paper's zero-phase FIR low-pass ("ZPLP"). A linear-phase FIR designed by the
// Kaiser window method from a pass-band edge (the cut-off) and a stop-band edge, run
// forward and backward with odd-reflection padding as scipy.signal.filtfilt does.
#include <Eigen/Core>
#include <complex>

namespace gyrorig::calib {

struct ZplpDesign {
  double sample_rate_Hz = 0.0;
  double cutoff_Hz = 0.0;        // pass-band edge
  double stop_Hz = 0.0;          // stop-band edge
  double attenuation_dB = 0.0;   // asked stop-band attenuation of one pass (ripple 10^(-A/20))
  double ideal_cutoff_Hz = 0.0;  // cut-off of the windowed ideal low-pass: (cutoff + stop) / 2
  double kaiser_beta = 0.0;
  Eigen::Index taps = 0;        // odd, so the delay (taps - 1) / 2 is a whole sample
  Eigen::Index pad_length = 0;  // samples reflected at each end (3 * taps, scipy's default)
  Eigen::VectorXd h;            // the taps, symmetric, sum exactly 1 (unit DC gain)
};

// Throws core::InputError unless 0 < cutoff < stop < fs / 2 and attenuation > 0.
ZplpDesign design_zplp(double sample_rate_Hz, double cutoff_Hz, double stop_Hz,
                       double attenuation_dB = 60.0);

// Causal FIR y[n] = sum_k h[k] x[n - k], with x[n < 0] = initial_value: the steady state of
// a constant input, which is what scipy's lfilter_zi * x[0] sets for an FIR filter.
Eigen::VectorXd fir_filter(const Eigen::Ref<const Eigen::VectorXd>& h,
                           const Eigen::Ref<const Eigen::VectorXd>& x, double initial_value);

// Forward-backward filtering: magnitude |H|^2, zero phase. Throws core::InputError when x is not
// longer than the padding.
Eigen::VectorXd zero_phase_filter(const ZplpDesign& design,
                                  const Eigen::Ref<const Eigen::VectorXd>& x);

// Frequency response of one pass at f (Hz).
std::complex<double> fir_response(const Eigen::Ref<const Eigen::VectorXd>& h, double f_Hz,
                                  double sample_rate_Hz);

// Zero-phase impulse response of the forward-backward pass (h correlated with itself,
// 2 * taps - 1 long, centred): what the filter does to one interior sample.
Eigen::VectorXd zero_phase_kernel(const ZplpDesign& design);

}  // namespace gyrorig::calib
