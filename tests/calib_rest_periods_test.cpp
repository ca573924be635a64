#include "rest_periods.hpp"

#include <gtest/gtest.h>

#include "calib_synthetic.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

using Eigen::Index;

TEST(RestPeriods, ShrinkCutsTheMarginAndDropsShortWindows) {
  const std::vector<std::vector<Index>> w = {{0, 1, 2, 3, 4, 5, 6}, {10, 11, 12, 13, 14}};
  const auto out = shrink(w, 2);
  ASSERT_EQ(out.size(), 1u);  // 5 samples are not more than 2 * 2 + 1
  EXPECT_EQ(out[0], (std::vector<Index>{2, 3, 4}));
  EXPECT_EQ(shrink(w, 0), w);
}

TEST(RestPeriods, MarksTheSamplesOfEveryWindow) {
  const auto syn = test::make_synthetic(test::SyntheticSpec{}, 1);
  CalibrationInput in = syn.input;
  in.rest_periods.push_back(TimeWindow{58.0, 59.0, "late"});
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(in.t_s.size());
  const RestSamples r = rest_samples(in, still, 50, 20.0);
  ASSERT_EQ(r.windows.size(), 2u);
  // [0, 4.9] s and [58, 59] s at 200 Hz, ends included.
  EXPECT_EQ(r.windows[0].size(), 981u);
  EXPECT_EQ(r.windows[1].size(), 201u);
  EXPECT_EQ(r.inner[0].size(), 981u - 100u);
  EXPECT_EQ(r.inner[1].size(), 201u - 100u);
  long marked = 0;
  for (char c : r.at_rest) marked += c;
  EXPECT_EQ(marked, 981 + 201);
  EXPECT_EQ(r.at_rest[981], 0);
  EXPECT_EQ(r.at_rest[11600], 1);
}

TEST(RestPeriods, RefusesMotionShortAndMissingWindows) {
  const auto syn = test::make_synthetic(test::SyntheticSpec{}, 1);
  CalibrationInput in = syn.input;
  Eigen::VectorXd omega = Eigen::VectorXd::Zero(in.t_s.size());
  omega(500) = 10.1;  // half the threshold, inside the inner part
  EXPECT_THROW(rest_samples(in, omega, 50, 20.0), core::InputError);
  omega(500) = 9.9;
  EXPECT_NO_THROW(rest_samples(in, omega, 50, 20.0));
  omega(10) = 100.0;  // within the kernel's reach of the window's edge: not at rest anyway
  EXPECT_NO_THROW(rest_samples(in, omega, 50, 20.0));
  in.rest_periods = {TimeWindow{1.0, 1.04, "blink"}};  // 9 samples
  EXPECT_THROW(rest_samples(in, omega, 50, 20.0), core::InputError);
  in.rest_periods.clear();
  EXPECT_THROW(rest_samples(in, omega, 50, 20.0), core::InputError);
}

}  // namespace
}  // namespace gyrorig::calib
