#include "gyrorig/calib/scale_estimate.hpp"

#include <gtest/gtest.h>

#include <string>
#include <tuple>

namespace gyrorig::calib {
namespace {

// The names are the keys calibration.json files the methods under (and judged_on quotes).
TEST(ScaleEstimate, MethodNamesAreTheCalibrationFileKeys) {
  EXPECT_STREQ(scale_method_name(ScaleMethod::histogram_mode), "histogram_mode");
  EXPECT_STREQ(scale_method_name(ScaleMethod::least_squares), "least_squares");
  EXPECT_STREQ(scale_method_name(ScaleMethod::total_least_squares), "total_least_squares");
  EXPECT_STREQ(scale_method_name(ScaleMethod::integrated), "integrated");
}

TEST(ScaleEstimate, KeepsTheEstimateAndNamesItsMethod) {
  const Estimate e = t_estimate(0.0019, 1e-5, 12.0, "moving-block bootstrap");
  const ScaleEstimate s = scale_estimate(ScaleMethod::integrated, e);
  EXPECT_EQ(s.method, ScaleMethod::integrated);
  const auto fields = [](const Estimate& x) {
    return std::tie(x.value, x.std_error, x.ci95_lo, x.ci95_hi, x.dof, x.uncertainty);
  };
  EXPECT_EQ(fields(s), fields(e));
}

}  // namespace
}  // namespace gyrorig::calib
