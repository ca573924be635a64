#include "gyrorig/calib/scale_correction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gyrorig/calib/stats.hpp"

namespace gyrorig::calib {
namespace {

TEST(ScaleCorrection, CombinesBothUncertaintiesWithWelchSatterthwaite) {
  // Both parts 2.004e-6 after scaling: the total sqrt(2) of it, with 4 x 10 dof.
  const ScaleCorrection c{1.002, 0.001, 1.002, 1.002, "a normal factor"};
  const ScaleEstimate kc =
      scale_estimate(ScaleMethod::integrated, t_estimate(2.0e-3, 2.0e-6, 10.0, "boot"));
  const ScaleEstimate out = apply_correction(kc, c);
  EXPECT_EQ(out.method, ScaleMethod::integrated);
  EXPECT_NEAR(out.value, 2.004e-3, 1e-15);
  EXPECT_NEAR(out.std_error, std::sqrt(2.0) * 2.004e-6, 1e-15);
  EXPECT_NEAR(out.dof, 40.0, 1e-9);
  // A normal factor: the interval is rebuilt around the value.
  EXPECT_NEAR(out.ci95_hi - out.value, student_t95(40.0) * out.std_error, 1e-15);
  EXPECT_NEAR(out.value - out.ci95_lo, student_t95(40.0) * out.std_error, 1e-15);
  EXPECT_EQ(out.uncertainty, "boot and a normal factor");
}

TEST(ScaleCorrection, AUniformRangeGivesTheUnionOfTheScaledIntervalsForEitherSign) {
  const ScaleCorrection c{1.002, 0.002 / std::sqrt(3.0) / 1.002, 1.0, 1.004, "a range"};
  for (const double kc : {2.0e-3, -0.83e-3}) {
    const ScaleEstimate e =
        scale_estimate(ScaleMethod::least_squares, normal_estimate(kc, 1e-6, "fit"));
    const ScaleEstimate out = apply_correction(e, c);
    EXPECT_NEAR(out.ci95_lo, std::min(e.ci95_lo, e.ci95_lo * 1.004), 1e-18) << kc;
    EXPECT_NEAR(out.ci95_hi, std::max(e.ci95_hi, e.ci95_hi * 1.004), 1e-18) << kc;
    EXPECT_NEAR(out.value, kc * 1.002, 1e-18);
  }
}

TEST(ScaleCorrection, NoCorrectionLeavesTheEstimateAsItWas) {
  const ScaleEstimate e =
      scale_estimate(ScaleMethod::histogram_mode, t_estimate(1.9e-3, 4e-6, 24.0, "boot"));
  const ScaleEstimate out = apply_correction(e, ScaleCorrection{});
  EXPECT_DOUBLE_EQ(out.value, e.value);
  EXPECT_DOUBLE_EQ(out.std_error, e.std_error);
  EXPECT_NEAR(out.dof, 24.0, 1e-12);
  EXPECT_DOUBLE_EQ(out.ci95_lo, e.ci95_lo);
  EXPECT_EQ(out.uncertainty, "boot");
}

}  // namespace
}  // namespace gyrorig::calib
