#include "gyrorig/sweep/ranking.hpp"

#include <cmath>

#include "gyrorig/calib/stats.hpp"

namespace gyrorig::sweep {

namespace {

std::vector<double> finite_values(const std::vector<double>& values) {
  std::vector<double> out;
  for (double v : values)
    if (std::isfinite(v)) out.push_back(v);
  return out;
}

}  // namespace

double sample_mean(const std::vector<double>& values) {
  const auto v = finite_values(values);
  if (v.empty()) return kNoValue;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double sample_sd(const std::vector<double>& values) {
  const auto v = finite_values(values);
  if (v.size() < 2) return kNoValue;
  const double m = sample_mean(v);
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

Interval95 mean_interval95(const std::vector<double>& values) {
  Interval95 r;
  r.n = finite_values(values).size();
  r.mean = sample_mean(values);
  if (r.n < 2) return r;
  r.dof = static_cast<double>(r.n - 1);
  const double half =
      calib::student_t95(r.dof) * sample_sd(values) / std::sqrt(static_cast<double>(r.n));
  r.lo = r.mean - half;
  r.hi = r.mean + half;
  return r;
}

Interval95 paired_difference95(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d;
  for (std::size_t j = 0; j < a.size() && j < b.size(); ++j)
    if (std::isfinite(a[j]) && std::isfinite(b[j])) d.push_back(a[j] - b[j]);
  return mean_interval95(d);
}

Interval95 welch_difference95(const std::vector<double>& a, const std::vector<double>& b) {
  Interval95 r;
  const auto fa = finite_values(a), fb = finite_values(b);
  r.n = fa.size() + fb.size();
  if (fa.empty() || fb.empty()) return r;
  r.mean = sample_mean(fa) - sample_mean(fb);
  if (fa.size() < 2 || fb.size() < 2) return r;
  const double na = static_cast<double>(fa.size()), nb = static_cast<double>(fb.size());
  const double va = std::pow(sample_sd(fa), 2) / na, vb = std::pow(sample_sd(fb), 2) / nb;
  if (va + vb == 0.0) {  // no scatter on either side: the difference is known exactly
    r.dof = na + nb - 2.0;
    r.lo = r.hi = r.mean;
    return r;
  }
  r.dof = (va + vb) * (va + vb) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  const double half = calib::student_t95(r.dof) * std::sqrt(va + vb);
  r.lo = r.mean - half;
  r.hi = r.mean + half;
  return r;
}

}  // namespace gyrorig::sweep
