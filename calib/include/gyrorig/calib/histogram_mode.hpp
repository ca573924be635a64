#pragma once
// Step 7: the paper's frequency-distribution method. Kc is where the histogram of the
// pointwise Kc(t) peaks.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace gyrorig::calib {

struct Histogram {
  std::string bin_rule;  // "freedman-diaconis" (or "scott" when the IQR is zero)
  double bin_width = 0.0;
  Eigen::VectorXd edges;     // bins + 1 edges, increasing
  std::vector<long> counts;  // per bin
  long outside = 0;          // samples beyond the plotted range
  Eigen::Index modal_bin = 0;
};

// Freedman-Diaconis bins of width 2 IQR n^(-1/3) over median +- 5 IQR (clipped to the data),
// so the few wild values near the turning points do not stretch the range; at most
// max_bins bins. Throws core::InputError for fewer than 10 values.
Histogram make_histogram(const Eigen::Ref<const Eigen::VectorXd>& values, long max_bins = 400);

// Recounts values into the bins of `shape` (same edges); returns the modal bin.
Eigen::Index recount(Histogram& shape, const Eigen::Ref<const Eigen::VectorXd>& values);

// The mode, refined inside the modal bin by the grouped-data formula
// L + w * (f0 - f-1) / ((f0 - f-1) + (f0 - f+1)): the vertex of the parabola through the
// modal bin and its neighbours, in the bin-centred form.
double histogram_mode(const Histogram& h);

}  // namespace gyrorig::calib
