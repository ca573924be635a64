#include "gyrorig/calib/zplp.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {
namespace {

// Kaiser's empirical window parameter for a stop-band attenuation of A dB.
double kaiser_beta_for(double A) {
  if (A > 50.0) return 0.1102 * (A - 8.7);
  if (A >= 21.0) return 0.5842 * std::pow(A - 21.0, 0.4) + 0.07886 * (A - 21.0);
  return 0.0;
}

}  // namespace

ZplpDesign design_zplp(double fs, double cutoff_Hz, double stop_Hz, double attenuation_dB) {
  if (!(fs > 0.0) || !(cutoff_Hz > 0.0) || !(stop_Hz > cutoff_Hz) || !(stop_Hz < 0.5 * fs) ||
      !(attenuation_dB > 0.0)) {
    throw core::InputError("ZPLP design needs 0 < cut-off (" + std::to_string(cutoff_Hz) +
                           " Hz) < stop (" + std::to_string(stop_Hz) +
                           " Hz) < half the sample rate (" + std::to_string(0.5 * fs) +
                           " Hz) and a positive attenuation");
  }
  ZplpDesign d;
  d.sample_rate_Hz = fs;
  d.cutoff_Hz = cutoff_Hz;
  d.stop_Hz = stop_Hz;
  d.attenuation_dB = attenuation_dB;
  d.ideal_cutoff_Hz = 0.5 * (cutoff_Hz + stop_Hz);
  d.kaiser_beta = kaiser_beta_for(attenuation_dB);
  // Kaiser's length formula: order M = (A - 7.95) / (2.285 * transition width in rad/sample).
  const double dw = 2.0 * core::kPi * (stop_Hz - cutoff_Hz) / fs;
  auto M = static_cast<Eigen::Index>(std::ceil((attenuation_dB - 7.95) / (2.285 * dw)));
  if (M < 2) M = 2;
  if (M % 2 != 0) ++M;  // even order: odd length, type I, a whole-sample delay
  d.taps = M + 1;
  d.pad_length = 3 * d.taps;
  d.h.resize(d.taps);
  const double fc = d.ideal_cutoff_Hz / fs;  // cycles per sample
  const double i0b = std::cyl_bessel_i(0.0, d.kaiser_beta);
  for (Eigen::Index k = 0; k <= M; ++k) {
    const double m = static_cast<double>(k) - 0.5 * static_cast<double>(M);
    const double arg = 2.0 * static_cast<double>(k) / static_cast<double>(M) - 1.0;
    const double w = std::cyl_bessel_i(0.0, d.kaiser_beta * std::sqrt(1.0 - arg * arg)) / i0b;
    const double ideal = m == 0.0 ? 2.0 * fc : std::sin(2.0 * core::kPi * fc * m) / (core::kPi * m);
    d.h(k) = ideal * w;
  }
  d.h /= d.h.sum();  // unit gain at DC: a constant rate passes exactly
  return d;
}

Eigen::VectorXd fir_filter(const Eigen::Ref<const Eigen::VectorXd>& h,
                           const Eigen::Ref<const Eigen::VectorXd>& x, double initial_value) {
  const Eigen::Index N = h.size(), n = x.size();
  Eigen::VectorXd ext(n + N - 1);
  ext.head(N - 1).setConstant(initial_value);
  ext.tail(n) = x;
  const Eigen::VectorXd hr = h.reverse();
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) y(i) = hr.dot(ext.segment(i, N));
  return y;
}

Eigen::VectorXd zero_phase_filter(const ZplpDesign& design,
                                  const Eigen::Ref<const Eigen::VectorXd>& x) {
  const Eigen::Index n = x.size(), pad = design.pad_length;
  if (n <= pad) {
    throw core::InputError(
        "the signal (" + std::to_string(n) + " samples) is too short for the ZPLP (" +
        std::to_string(design.taps) + " taps, " + std::to_string(pad) +
        " samples of padding); record longer or raise the cut-off and stop band");
  }
  // Odd reflection about the end samples keeps the value and the slope continuous there.
  Eigen::VectorXd ext(n + 2 * pad);
  for (Eigen::Index j = 0; j < pad; ++j) {
    ext(j) = 2.0 * x(0) - x(pad - j);
    ext(pad + n + j) = 2.0 * x(n - 1) - x(n - 2 - j);
  }
  ext.segment(pad, n) = x;
  Eigen::VectorXd fwd = fir_filter(design.h, ext, ext(0));
  Eigen::VectorXd rev = fwd.reverse();
  Eigen::VectorXd back = fir_filter(design.h, rev, rev(0));
  return back.reverse().segment(pad, n);
}

std::complex<double> fir_response(const Eigen::Ref<const Eigen::VectorXd>& h, double f_Hz,
                                  double sample_rate_Hz) {
  std::complex<double> H = 0.0;
  const double w = 2.0 * core::kPi * f_Hz / sample_rate_Hz;
  for (Eigen::Index k = 0; k < h.size(); ++k) {
    H += h(k) * std::polar(1.0, -w * static_cast<double>(k));
  }
  return H;
}

Eigen::VectorXd zero_phase_kernel(const ZplpDesign& design) {
  const Eigen::Index N = design.taps;
  Eigen::VectorXd g(2 * N - 1);
  for (Eigen::Index m = -(N - 1); m <= N - 1; ++m) {
    const Eigen::Index len = N - std::abs(m);
    g(m + N - 1) = m >= 0 ? design.h.head(len).dot(design.h.segment(m, len))
                          : design.h.segment(-m, len).dot(design.h.head(len));
  }
  return g;
}

}  // namespace gyrorig::calib
