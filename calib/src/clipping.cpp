#include "gyrorig/calib/clipping.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace gyrorig::calib {

namespace {

using Eigen::Index;

struct Level {
  Index samples = 0, runs = 0, last = -1;
};

// The runs of samples within tol of `level` (sign: +1 at or above, -1 at or below).
Level runs_at(const Eigen::VectorXd& V, double level, double tol, int sign, Index min_run) {
  Level out;
  Index run = 0;
  for (Index k = 0; k <= V.size(); ++k) {
    const bool at = k < V.size() && sign * (V[k] - level) >= -tol;
    if (at) {
      ++run;
      continue;
    }
    if (run >= min_run) {
      out.samples += run;
      ++out.runs;
      out.last = k - 1;
    }
    run = 0;
  }
  return out;
}

}  // namespace

Clipping detect_clipping(const Eigen::VectorXd& V, double lsb_V, Index min_run_samples,
                         Index min_runs) {
  Clipping c;
  if (V.size() == 0) return c;
  const double tol = std::max(1.5 * lsb_V, 1e-4);
  const double hi = V.maxCoeff(), lo = V.minCoeff();
  std::string what;
  for (const auto& [level, sign, name] : {std::tuple{hi, 1, "high"}, std::tuple{lo, -1, "low"}}) {
    const Level l = runs_at(V, level, tol, sign, min_run_samples);
    if (l.runs < min_runs) continue;
    c.samples += l.samples;
    c.runs += l.runs;
    c.last = std::max(c.last, l.last);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s flat top at %.4f V: %ld samples in %ld runs",
                  what.empty() ? "" : "; ", name, level, static_cast<long>(l.samples),
                  static_cast<long>(l.runs));
    what += buf;
  }
  c.reason = what;
  return c;
}

}  // namespace gyrorig::calib
