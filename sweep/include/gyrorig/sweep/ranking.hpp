#pragma once
// How sure a sweep's ranking is: the 95 % Student t interval of a point's mean objective over
// its seeds, and of its difference to the best point, paired seed by seed when the seeds are
// common (sweep_file.hpp) and by Welch's two-sample interval when they are not. A point whose
// difference's interval holds 0 is not distinguishable from the best by these seeds.
#include <cstddef>
#include <vector>

#include "gyrorig/sweep/engine.hpp"

namespace gyrorig::sweep {

// The mean of the finite values (kNoValue when none), and their sample (n - 1) sd (kNoValue
// for fewer than two).
double sample_mean(const std::vector<double>& values);
double sample_sd(const std::vector<double>& values);

struct Interval95 {
  double mean = kNoValue;  // the estimate: a mean, or a difference of means
  double lo = kNoValue, hi = kNoValue;
  std::size_t n = 0;  // values (pairs) used
  double dof = kNoValue;
  bool holds_zero() const { return lo <= 0.0 && 0.0 <= hi; }  // false without an interval
};

// mean +- t95(n - 1) sd / sqrt(n) over the finite values; no lo, hi for fewer than two.
Interval95 mean_interval95(const std::vector<double>& values);
// a[j] - b[j] over the j where both are finite, as mean_interval95 of those differences.
Interval95 paired_difference95(const std::vector<double>& a, const std::vector<double>& b);
// mean(a) - mean(b) +- t95(nu) sqrt(sa^2 / na + sb^2 / nb), nu by Welch-Satterthwaite; no
// lo, hi unless both have two finite values. Both sds 0: the interval is the difference itself.
Interval95 welch_difference95(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace gyrorig::sweep
