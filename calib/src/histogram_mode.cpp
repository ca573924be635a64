#include "gyrorig/calib/histogram_mode.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gyrorig/calib/stats.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {

Histogram make_histogram(const Eigen::Ref<const Eigen::VectorXd>& values, long max_bins) {
  const Eigen::Index n = values.size();
  if (n < 10) {
    throw core::InputError("only " + std::to_string(n) +
                           " pointwise scale factors: too few for a frequency distribution");
  }
  std::vector<double> v(values.data(), values.data() + n);
  const double q1 = quantile_of(v, 0.25), q3 = quantile_of(v, 0.75), med = quantile_of(v, 0.5);
  const double lo_data = values.minCoeff(), hi_data = values.maxCoeff();
  Histogram h;
  double iqr = q3 - q1;
  double width = 2.0 * iqr * std::pow(static_cast<double>(n), -1.0 / 3.0);
  h.bin_rule = "freedman-diaconis";
  double lo = std::max(lo_data, med - 5.0 * iqr), hi = std::min(hi_data, med + 5.0 * iqr);
  if (!(width > 0.0)) {
    // More than half the values equal: Scott's rule on the standard deviation instead.
    const double sd = std::sqrt(variance_of(values));
    h.bin_rule = "scott";
    width = 3.49 * sd * std::pow(static_cast<double>(n), -1.0 / 3.0);
    lo = lo_data;
    hi = hi_data;
    if (!(width > 0.0)) {  // all values equal: one bin around them
      width = std::max(1e-12, std::abs(med) * 1e-6);
      lo = med - 0.5 * width;
      hi = med + 0.5 * width;
    }
  }
  // floor + 1 so that the largest value falls inside the last half-open bin.
  long bins = static_cast<long>(std::floor((hi - lo) / width)) + 1;
  if (bins > max_bins) {
    bins = max_bins;
    width = (hi - lo) / static_cast<double>(bins);
  }
  // Centre the bins on the range so the edges do not depend on where the data starts.
  const double centre = 0.5 * (lo + hi);
  lo = centre - 0.5 * width * static_cast<double>(bins);
  h.bin_width = width;
  h.edges = Eigen::VectorXd::LinSpaced(bins + 1, lo, lo + width * static_cast<double>(bins));
  recount(h, values);
  return h;
}

Eigen::Index recount(Histogram& h, const Eigen::Ref<const Eigen::VectorXd>& values) {
  const auto bins = static_cast<long>(h.edges.size() - 1);
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  h.outside = 0;
  const double lo = h.edges(0), inv_w = 1.0 / h.bin_width;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const double pos = (values(i) - lo) * inv_w;
    if (pos >= 0.0 && pos < static_cast<double>(bins)) {
      ++h.counts[static_cast<std::size_t>(pos)];
    } else {
      ++h.outside;
    }
  }
  h.modal_bin = std::max_element(h.counts.begin(), h.counts.end()) - h.counts.begin();
  return h.modal_bin;
}

double histogram_mode(const Histogram& h) {
  const auto m = static_cast<std::size_t>(h.modal_bin);
  const auto f = [&](long k) {
    return k < 0 || k >= static_cast<long>(h.counts.size())
               ? 0.0
               : static_cast<double>(h.counts[static_cast<std::size_t>(k)]);
  };
  const auto mk = static_cast<long>(m);
  const double d1 = f(mk) - f(mk - 1), d2 = f(mk) - f(mk + 1);
  const double frac = d1 + d2 > 0.0 ? d1 / (d1 + d2) : 0.5;
  return h.edges(h.modal_bin) + frac * h.bin_width;
}

}  // namespace gyrorig::calib
