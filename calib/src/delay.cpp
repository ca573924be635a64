#include "gyrorig/calib/delay.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gyrorig::calib {

double estimate_delay_samples(const Eigen::Ref<const Eigen::VectorXd>& ref,
                              const Eigen::Ref<const Eigen::VectorXd>& sig, Eigen::Index begin,
                              Eigen::Index end, Eigen::Index max_lag) {
  const Eigen::Index n = std::min(ref.size(), sig.size());
  // The reference window is fixed and shrunk so every lagged signal sample exists.
  const Eigen::Index b = std::max(begin, max_lag), e = std::min(end, n - max_lag);
  if (e - b < 3) return 0.0;
  const Eigen::Index len = e - b;
  const Eigen::VectorXd r = ref.segment(b, len).array() - ref.segment(b, len).mean();
  // Normalized by the shifted segment's own spread: for a decaying swing the raw sum carries
  // the envelope's exp(-sigma k), which tilts the peak by -sigma h / (w h)^2 samples (about
  // half a sample for the paper's pendulum).
  std::vector<double> c(static_cast<std::size_t>(2 * max_lag + 1));
  for (Eigen::Index k = -max_lag; k <= max_lag; ++k) {
    const auto seg = sig.segment(b + k, len);
    const Eigen::VectorXd s = seg.array() - seg.mean();
    const double norm = s.norm();
    c[static_cast<std::size_t>(k + max_lag)] = norm > 0.0 ? std::abs(s.dot(r)) / norm : 0.0;
  }
  const auto best = static_cast<Eigen::Index>(std::max_element(c.begin(), c.end()) - c.begin());
  double frac = 0.0;
  if (best > 0 && best < 2 * max_lag) {
    const double cm = c[static_cast<std::size_t>(best - 1)], c0 = c[static_cast<std::size_t>(best)],
                 cp = c[static_cast<std::size_t>(best + 1)];
    const double curv = cm - 2.0 * c0 + cp;
    if (curv < 0.0) frac = std::clamp(0.5 * (cm - cp) / curv, -0.5, 0.5);
  }
  return static_cast<double>(best - max_lag) + frac;
}

Eigen::VectorXd advance_signal(const Eigen::Ref<const Eigen::VectorXd>& x, double d) {
  // Four-point Lagrange (cubic) interpolation: its gain error at w is O((w T)^4), where linear
  // interpolation's mu (1 - mu) (1 - cos wT) would shrink a 0.7 Hz swing by up to 1.2e-4.
  const Eigen::Index n = x.size();
  Eigen::VectorXd y(n);
  const double whole = std::floor(d);
  const double mu = d - whole;
  const auto shift = static_cast<Eigen::Index>(whole);
  const double wm = -mu * (mu - 1.0) * (mu - 2.0) / 6.0;
  const double w0 = (mu + 1.0) * (mu - 1.0) * (mu - 2.0) / 2.0;
  const double w1 = -(mu + 1.0) * mu * (mu - 2.0) / 2.0;
  const double w2 = (mu + 1.0) * mu * (mu - 1.0) / 6.0;
  auto at = [&](Eigen::Index j) { return x(std::clamp<Eigen::Index>(j, 0, n - 1)); };
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j = i + shift;
    y(i) = wm * at(j - 1) + w0 * at(j) + w1 * at(j + 1) + w2 * at(j + 2);
  }
  return y;
}

}  // namespace gyrorig::calib
