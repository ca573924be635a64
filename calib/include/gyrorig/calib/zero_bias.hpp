#pragma once
// Step 5: the zero bias ZB, the mean gyro voltage while the pendulum is at rest.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace gyrorig::calib {

struct TimeWindow {
  double start_s = 0.0;
  double end_s = 0.0;
  std::string what;  // e.g. "held at the stopper"
};

struct ZeroBias {
  double value_V = 0.0;
  double std_error_V = 0.0;  // statistical (effective sample size) and quantization parts
  double std_V = 0.0;        // scatter of the samples at rest
  double tau_samples = 1.0;  // integrated autocorrelation time of the rest samples
  Eigen::Index n_samples = 0;
};

// Indices of the samples with start_s <= t <= end_s of any window, in order.
std::vector<Eigen::Index> samples_in_windows(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                                             const std::vector<TimeWindow>& windows);

// ZB over the samples `rest` of V. The standard error of a mean of correlated samples is
// s * sqrt(tau / n) per window (windows pooled by their share of samples). When the noise is
// small against the ADC step `lsb_V` (0: unknown) the samples stop dithering and the mean can
// be off by up to lsb / pi * exp(-2 pi^2 s^2 / lsb^2) (the Gaussian-input quantization bias);
// that bound, taken as uniform, is added in quadrature. Throws core::InputError for fewer than 10
// samples or non-finite values.
ZeroBias estimate_zero_bias(const Eigen::Ref<const Eigen::VectorXd>& V,
                            const std::vector<std::vector<Eigen::Index>>& rest_windows,
                            double lsb_V);

}  // namespace gyrorig::calib
