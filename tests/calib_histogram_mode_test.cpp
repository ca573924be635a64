#include "gyrorig/calib/histogram_mode.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

TEST(HistogramMode, FreedmanDiaconisWidthAndCounts) {
  // 1000 values 0.000, 0.001, ..., 0.999: IQR = 0.4995 (type 7), width 2 IQR / 10 = 0.0999;
  // range median +- 5 IQR covers all the data, so nothing is outside; floor(0.999 / 0.0999)
  // + 1 = 11 bins keep the largest value inside.
  Eigen::VectorXd v(1000);
  for (Eigen::Index i = 0; i < 1000; ++i) v(i) = static_cast<double>(i) * 1e-3;
  const Histogram h = make_histogram(v);
  EXPECT_EQ(h.bin_rule, "freedman-diaconis");
  EXPECT_NEAR(h.bin_width, 2.0 * 0.4995 / 10.0, 1e-12);
  long total = h.outside;
  for (long c : h.counts) total += c;
  EXPECT_EQ(total, 1000);
  EXPECT_EQ(h.outside, 0);
  EXPECT_EQ(h.counts.size(), 11u);
  EXPECT_LE(h.edges(0), 0.0);
  EXPECT_GT(h.edges(11), 0.999);
}

// Type-7 quantile of sorted values, written out here so the test does not lean on stats.cpp.
double sorted_quantile(const std::vector<double>& s, double p) {
  const double h = p * static_cast<double>(s.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(h));
  return k + 1 < s.size() ? s[k] + (h - static_cast<double>(k)) * (s[k + 1] - s[k]) : s[k];
}

TEST(HistogramMode, OutlierClustersBeyondFiveIqrAreClippedOut) {
  // 1000 values evenly over [0, 1) and clusters of 150 wild values at 9 and at -8 (turning
  // points' Kc(t) blown up by a near-zero rate): the bins span median +- 5 IQR, inside the
  // data on both sides, so the clusters are counted outside, not binned.
  Eigen::VectorXd v(1300);
  for (Eigen::Index i = 0; i < 1000; ++i) v(i) = static_cast<double>(i) * 1e-3;
  v.segment(1000, 150).setConstant(9.0);
  v.tail(150).setConstant(-8.0);
  std::vector<double> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end());
  const double q1 = sorted_quantile(s, 0.25), q3 = sorted_quantile(s, 0.75);
  const double med = sorted_quantile(s, 0.5), iqr = q3 - q1;
  const double width = 2.0 * iqr * std::cbrt(1.0 / 1300.0);
  const double lo = med - 5.0 * iqr, hi = med + 5.0 * iqr;
  // Both clusters lie beyond the range: what the test is about.
  ASSERT_GT(lo, -8.0);
  ASSERT_LT(hi, 9.0);
  const long bins = static_cast<long>(std::floor((hi - lo) / width)) + 1;
  const Histogram h = make_histogram(v);
  EXPECT_EQ(h.bin_rule, "freedman-diaconis");
  EXPECT_NEAR(h.bin_width, width, 1e-12);  // exact up to rounding of the same formula
  ASSERT_EQ(h.counts.size(), static_cast<std::size_t>(bins));
  // The bins are centred on [lo, hi]: the same edges to rounding.
  EXPECT_NEAR(h.edges(0), 0.5 * (lo + hi) - 0.5 * width * static_cast<double>(bins), 1e-12);
  EXPECT_EQ(h.outside, 300);
  long inside = 0;
  for (long c : h.counts) inside += c;
  EXPECT_EQ(inside, 1000);
  // Unclipped, either cluster of 150 equal values would outnumber any bin of the spread
  // (about 120 each) and be the mode.
  EXPECT_GT(histogram_mode(h), 0.0);
  EXPECT_LT(histogram_mode(h), 1.0);
}

TEST(HistogramMode, ScottRuleWhenMostValuesAreEqual) {
  // 60 of 100 values equal (1.0): the quartiles coincide, the IQR is 0, and the bins follow
  // Scott's rule 3.49 sd n^(-1/3) over the whole data instead.
  Eigen::VectorXd v(100);
  for (Eigen::Index i = 0; i < 20; ++i) {
    v(i) = 0.5 + 0.02 * static_cast<double>(i);       // 0.50 ... 0.88
    v(80 + i) = 1.2 + 0.05 * static_cast<double>(i);  // 1.20 ... 2.15
  }
  v.segment(20, 60).setConstant(1.0);
  const double mean = v.mean();
  const double sd = std::sqrt((v.array() - mean).square().sum() / 99.0);  // n - 1
  const double width = 3.49 * sd * std::cbrt(1.0 / 100.0);
  const double lo_data = 0.5, hi_data = 2.15;
  const long bins = static_cast<long>(std::floor((hi_data - lo_data) / width)) + 1;
  const double lo = 0.5 * (lo_data + hi_data) - 0.5 * width * static_cast<double>(bins);
  const Histogram h = make_histogram(v);
  EXPECT_EQ(h.bin_rule, "scott");
  EXPECT_NEAR(h.bin_width, width, 1e-12);  // the same formula, to rounding
  ASSERT_EQ(h.counts.size(), static_cast<std::size_t>(bins));
  EXPECT_NEAR(h.edges(0), lo, 1e-12);
  EXPECT_EQ(h.outside, 0);  // Scott's range is the whole data
  // The counts and the grouped-data mode, recomputed by hand from the same edges.
  std::vector<long> counts(static_cast<std::size_t>(bins), 0);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    ++counts[static_cast<std::size_t>(std::floor((v(i) - lo) * (1.0 / width)))];
  EXPECT_EQ(h.counts, counts);
  const auto m = static_cast<std::size_t>((1.0 - lo) / width);  // the bin holding the 60
  ASSERT_EQ(static_cast<std::size_t>(h.modal_bin), m);
  const double f0 = static_cast<double>(counts[m]);
  const double d1 = f0 - (m > 0 ? static_cast<double>(counts[m - 1]) : 0.0);
  const double d2 = f0 - (m + 1 < counts.size() ? static_cast<double>(counts[m + 1]) : 0.0);
  const double mode = lo + width * (static_cast<double>(m) + d1 / (d1 + d2));
  EXPECT_NEAR(histogram_mode(h), mode, 1e-12);
  // And the answer is right: within the modal bin of the true mode 1.0.
  EXPECT_NEAR(histogram_mode(h), 1.0, width);
}

TEST(HistogramMode, GroupedDataFormulaByHand) {
  Histogram h;
  h.bin_width = 1.0;
  h.edges = Eigen::VectorXd::LinSpaced(5, 0.0, 4.0);
  h.counts = {2, 6, 10, 4};
  h.modal_bin = 2;
  // L + w (f0 - f-1) / ((f0 - f-1) + (f0 - f+1)) = 2 + 4 / (4 + 6) = 2.4.
  EXPECT_DOUBLE_EQ(histogram_mode(h), 2.4);
  h.counts = {0, 5, 10, 5};
  EXPECT_DOUBLE_EQ(histogram_mode(h), 2.5);  // symmetric neighbours: the bin centre
}

TEST(HistogramMode, ModeOfASkewedSampleIsItsPeakNotItsMean) {
  // Gamma(k = 3, theta = 1) has mode 2 and mean 3; its sum-of-exponentials sample.
  Rng rng(21);
  const Eigen::Index n = 200000;
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    v(i) = -std::log(1.0 - rng.uniform()) - std::log(1.0 - rng.uniform()) -
           std::log(1.0 - rng.uniform());
  }
  const Histogram h = make_histogram(v);
  // Bin width 2 IQR n^-1/3 = 0.06; a parabola-refined mode of a smooth peak lands within a
  // fraction of a bin, and counting noise (~1 %) flattens the top: half a bin.
  EXPECT_NEAR(histogram_mode(h), 2.0, 0.5 * h.bin_width + 0.02);
  EXPECT_GT(std::abs(v.mean() - 2.0), 0.9);
}

TEST(HistogramMode, RecountKeepsTheBins) {
  Eigen::VectorXd v(100);
  for (Eigen::Index i = 0; i < 100; ++i) v(i) = static_cast<double>(i % 10);
  Histogram h = make_histogram(v);
  const Eigen::VectorXd edges = h.edges;
  Eigen::VectorXd w = Eigen::VectorXd::Constant(40, 7.2);
  recount(h, w);
  EXPECT_EQ(h.edges, edges);
  EXPECT_NEAR(histogram_mode(h), 7.2, h.bin_width);
}

TEST(HistogramMode, DegenerateInputs) {
  EXPECT_THROW(make_histogram(Eigen::VectorXd::Zero(5)), core::InputError);
  const Histogram h = make_histogram(Eigen::VectorXd::Constant(50, 0.002));
  EXPECT_NEAR(histogram_mode(h), 0.002, 1e-6 * 0.002);
}

// Bins are half-open [edge k, edge k + 1): a value on the first edge is in the first bin, one
// on the last edge is outside.
TEST(HistogramMode, RecountBinsAreHalfOpen) {
  Histogram h;
  h.bin_width = 1.0;
  h.edges = Eigen::VectorXd::LinSpaced(4, 0.0, 3.0);
  recount(h, Eigen::Vector4d(0.0, 0.5, 2.5, 3.0));
  EXPECT_EQ(h.counts, (std::vector<long>{2, 0, 1}));
  EXPECT_EQ(h.outside, 1);
}

}  // namespace
}  // namespace gyrorig::calib
