#include "rounded_noise.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "measurement_noise.hpp"

namespace gyrorig::calib {

using Eigen::Index;

namespace {

constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;

// One window's samples as counts per code, the codes counted from the window's lowest.
struct Codes {
  std::vector<double> code, count;
  double span() const { return code.empty() ? 0.0 : code.back() - code.front(); }
};

// P(lo < Z < hi) for a standard normal, each tail through its own erfc, so that a code far
// out in either tail keeps its digits (no 1 - 1 cancellation).
double interval_probability(double lo, double hi) {
  if (lo > 0.0) return 0.5 * (std::erfc(lo * kInvSqrt2) - std::erfc(hi * kInvSqrt2));
  return 0.5 * (std::erfc(-hi * kInvSqrt2) - std::erfc(-lo * kInvSqrt2));
}

double density(double z) { return kInvSqrt2Pi * std::exp(-0.5 * z * z); }

// The window's score in its place mu, its derivative in mu, and its score in sigma, each
// times a positive factor that keeps its sign (all in codes).
struct Score {
  double mu = 0.0, mu_slope = 0.0, sigma = 0.0;
};

Score score(const Codes& c, double mu, double sigma) {
  Score s;
  for (std::size_t i = 0; i < c.code.size(); ++i) {
    const double lo = (c.code[i] - 0.5 - mu) / sigma, hi = (c.code[i] + 0.5 - mu) / sigma;
    const double p = interval_probability(lo, hi), flo = density(lo), fhi = density(hi);
    const double d = flo - fhi, m = lo * flo - hi * fhi;
    s.mu += c.count[i] * d / p;
    s.mu_slope += c.count[i] * (m * p - d * d) / (p * p);
    s.sigma += c.count[i] * m / p;
  }
  return s;
}

// The window's most likely place at this sigma: Newton on the score, kept inside a bracket
// where it changes sign (the log-likelihood is concave in mu, so the score falls through 0
// once between the lowest code's lower edge and the highest's upper edge).
double best_place(const Codes& c, double sigma) {
  double lo = c.code.front() - 0.5, hi = c.code.back() + 0.5, mu = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const Score s = score(c, mu, sigma);
    if (s.mu > 0.0) lo = mu;
    if (s.mu < 0.0) hi = mu;
    if (s.mu == 0.0) return mu;
    // mu_slope is sigma times the derivative of s.mu, hence sigma in the step.
    double next = s.mu_slope < 0.0 ? mu - sigma * s.mu / s.mu_slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - mu) <= 1e-14 * (1.0 + std::abs(mu))) return next;
    mu = next;
  }
  return mu;
}

// The profile likelihood's score in sigma, each window at its own best place.
double profile_score(const std::vector<Codes>& windows, double sigma) {
  double s = 0.0;
  for (const Codes& c : windows) s += score(c, best_place(c, sigma), sigma).sigma;
  return s;
}

// The windows' codes, or none if a sample is off the grid of step lsb from its window's lowest.
std::vector<Codes> codes_of(const Eigen::VectorXd& raw,
                            const std::vector<std::vector<Index>>& windows, double lsb) {
  std::vector<Codes> out;
  for (const auto& w : windows) {
    if (w.size() < 2) continue;
    double low = raw(w.front());
    for (Index i : w) low = std::min(low, raw(i));
    std::map<long long, double> counts;
    for (Index i : w) {
      const double k = std::round((raw(i) - low) / lsb);
      if (!(std::abs(raw(i) - low - k * lsb) <= 1e-6 * lsb) || k > 1e6) return {};
      counts[static_cast<long long>(k)] += 1.0;
    }
    Codes c;
    for (const auto& [k, n] : counts) {
      c.code.push_back(static_cast<double>(k));
      c.count.push_back(n);
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

RoundedNoise rounded_noise(const Eigen::VectorXd& raw,
                           const std::vector<std::vector<Index>>& windows, double lsb) {
  const double scatter = pooled_variance(raw, windows);
  RoundedNoise out;
  const double step_variance = lsb > 0.0 ? lsb * lsb / 12.0 : 0.0;
  out.swing_variance = std::max(scatter, step_variance);
  out.analog_variance = out.swing_variance - step_variance;
  if (!(lsb > 0.0) || !(scatter < lsb * lsb)) return out;
  const std::vector<Codes> windows_codes = codes_of(raw, windows, lsb);
  if (windows_codes.empty()) return out;
  // Below sigma_lo (in codes) the farthest code edge lies 30 sigma out, where the normal's
  // tail nears the double's range; a rest on one code per window has its maximum there.
  double span = 0.0;
  for (const Codes& c : windows_codes) span = std::max(span, c.span());
  // A rest that scatters under a code but spans 59 or more is no normal's (a spike): the floor
  // would pass the bracket's top, so its scatter is taken as it is.
  if (span >= 59.0) return out;
  double lo = std::log((span + 1.0) / 30.0), hi = std::log(2.0);
  if (profile_score(windows_codes, std::exp(lo)) <= 0.0) {
    hi = lo;
  } else if (profile_score(windows_codes, std::exp(hi)) >= 0.0) {
    lo = hi;
  }
  // Bisection to 2^-40 of the bracket: the score's sign is resolved to the last bits near the
  // maximum, so a different CPU's last-bit erfc or exp moves sigma by less than the rounding
  // below, which keeps calibration.json's bytes the same on every machine.
  for (int it = 0; it < 40 && lo < hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (profile_score(windows_codes, std::exp(mid)) > 0.0 ? lo : hi) = mid;
  }
  const double sigma = std::exp(0.5 * (lo + hi));
  const double quantum = 1e-7;  // of lsb^2: 1e-6 of the variance or less for sigma >= 0.3 LSB
  out.analog_variance = std::round(sigma * sigma / quantum) * quantum * lsb * lsb;
  out.swing_variance = out.analog_variance + step_variance;
  out.fitted = true;
  return out;
}

}  // namespace gyrorig::calib
