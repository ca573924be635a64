#include "gyrorig/calib/histogram_mode.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace gyrorig::calib
