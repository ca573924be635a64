#include "gyrorig/sensors/noise.hpp"

#include <algorithm>
#include <cmath>
#include "gyrorig/core/units.hpp"

namespace gyrorig::sensors {

namespace {
using core::kPi;
constexpr int kPerDecade = 2;  // ripple of the bank's Allan floor well under 1 % (docs/sensors.md)
}  // namespace

void add_white_noise(Eigen::Ref<Eigen::VectorXd> x, double density_per_rtHz, double rate_Hz,
                     core::RandomStream& stream) {
  if (density_per_rtHz == 0.0) return;
  stream.add_normal(x, density_per_rtHz * std::sqrt(rate_Hz));
}

FlickerBank flicker_bank(double bias_instability, double tau_min_s, double tau_max_s) {
  FlickerBank bank;
  if (bias_instability == 0.0) return bank;
  const double decades = std::log10(tau_max_s / tau_min_s);
  const int n = std::max(2, static_cast<int>(std::ceil(decades * kPerDecade - 1e-9)) + 1);
  const double ratio = std::pow(tau_max_s / tau_min_s, 1.0 / (n - 1));
  // A log-spaced bank of Lorentzians 2 s^2 tau / (1 + (2 pi f tau)^2) with equal s^2 sums to
  // s^2 / (2 f ln r) between the band's corners: 1/f with B^2 / (2 pi) = s^2 / (2 ln r).
  const double sigma = bias_instability * std::sqrt(std::log(ratio) / kPi);
  for (int i = 0; i < n; ++i) {
    bank.tau_s.push_back(tau_min_s * std::pow(ratio, i));
    bank.sigma.push_back(sigma);
  }
  return bank;
}

double flicker_bank_allan_variance(const FlickerBank& bank, double tau_s) {
  // For autocovariance q exp(-|s| / T): the double integral of it over a window of length t is
  // I(t) = 2 q T (t - T (1 - exp(-t / T))), and the Allan variance is (4 I(tau) - I(2 tau)) /
  // (2 tau^2), from Var(mean) = I(tau) / tau^2 and the covariance of adjacent means.
  double sum = 0.0;
  for (std::size_t i = 0; i < bank.tau_s.size(); ++i) {
    const double q = bank.sigma[i] * bank.sigma[i], t = bank.tau_s[i];
    auto integral = [&](double w) { return 2.0 * q * t * (w + t * std::expm1(-w / t)); };
    sum += (4.0 * integral(tau_s) - integral(2.0 * tau_s)) / (2.0 * tau_s * tau_s);
  }
  return sum;
}

int slow_noise_decimation(double rate_Hz, double tau_min_s) {
  const double step_s = std::min(0.01, tau_min_s / 10.0);
  return std::max(1, static_cast<int>(std::floor(step_s * rate_Hz + 1e-9)));
}

Eigen::VectorXd slow_bias(const FlickerBank& bank, double random_walk_per_rts, double rate_Hz,
                          Eigen::Index n, int decimation, core::RandomStream& bias_stream,
                          core::RandomStream& walk_stream) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  if (n == 0 || (bank.tau_s.empty() && random_walk_per_rts == 0.0)) return out;
  const double h = decimation / rate_Hz;
  const Eigen::Index coarse = (n - 1) / decimation + 2;  // covers the last internal sample
  Eigen::VectorXd c = Eigen::VectorXd::Zero(coarse);
  // Gauss-Markov, exactly discretised: x_{j+1} = rho x_j + w, rho = exp(-h / tau),
  // Var(w) = sigma^2 (1 - rho^2), so the steady-state variance stays sigma^2.
  for (std::size_t i = 0; i < bank.tau_s.size(); ++i) {
    const double rho = std::exp(-h / bank.tau_s[i]);
    const double drive = bank.sigma[i] * std::sqrt(-std::expm1(-2.0 * h / bank.tau_s[i]));
    double x = bank.sigma[i] * bias_stream.normal();
    for (Eigen::Index j = 0; j < coarse; ++j) {
      c[j] += x;
      x = rho * x + drive * bias_stream.normal();
    }
  }
  // Rate random walk: b_{j+1} = b_j + K sqrt(h) w, b_0 = 0.
  if (random_walk_per_rts != 0.0) {
    const double step = random_walk_per_rts * std::sqrt(h);
    double b = 0.0;
    for (Eigen::Index j = 0; j < coarse; ++j) {
      c[j] += b;
      b += step * walk_stream.normal();
    }
  }
  // Linear interpolation, one coarse interval at a time (no division per sample).
  const double inv = 1.0 / decimation;
  for (Eigen::Index j = 0, k = 0; k < n; ++j) {
    const double c0 = c[j], dc = (c[j + 1] - c[j]) * inv;
    for (int i = 0; i < decimation && k < n; ++i, ++k) out[k] = c0 + dc * i;
  }
  return out;
}

}  // namespace gyrorig::sensors
