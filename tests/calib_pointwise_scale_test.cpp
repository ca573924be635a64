#include "gyrorig/calib/pointwise_scale.hpp"

#include <gtest/gtest.h>

namespace gyrorig::calib {
namespace {

TEST(PointwiseScale, RatioOnlyAboveTheThresholdInsideTheWindow) {
  Eigen::VectorXd V(6), w(6);
  w << 50, -5, -40, 30, 100, -100;
  V = (0.002 * w).array() + 1.5;
  V(3) += 0.003;  // one sample 0.1 mV/(deg/s) off
  const PointwiseScale p = pointwise_scale(V, 1.5, w, 20.0, 0, 5);
  EXPECT_EQ(p.index, (std::vector<Eigen::Index>{0, 2, 3, 4}));  // not 1 (slow), not 5 (outside)
  ASSERT_EQ(p.kc_V_per_dps.size(), 4);
  EXPECT_NEAR(p.kc_V_per_dps(0), 0.002, 1e-15);
  EXPECT_NEAR(p.kc_V_per_dps(1), 0.002, 1e-15);
  EXPECT_NEAR(p.kc_V_per_dps(2), 0.002 + 0.003 / 30.0, 1e-15);
  EXPECT_EQ(p.threshold_dps, 20.0);
}

}  // namespace
}  // namespace gyrorig::calib
