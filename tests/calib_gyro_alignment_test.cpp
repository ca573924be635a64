#include "gyro_alignment.hpp"

#include <gtest/gtest.h>

#include "calib_steps.hpp"

namespace gyrorig::calib {
namespace {

// A noiseless gyro 4 ms (0.8 samples) behind the true rate: the cross-correlation finds the
// lag to within the parabola's refinement, and advancing by it lines V up with omega.
TEST(GyroAlignment, FindsAndUndoesTheGyrosLag) {
  auto spec = test::noiseless_spec();
  spec.gyros[0].delay_s = 0.004;
  const auto s = test::run_steps(spec, 1);
  EXPECT_NEAR(s.gyro.delay_s, 0.004, 2e-4);
  const auto& g = spec.gyros[0];
  const Eigen::Index b = s.swing.begin, n = s.swing.end - s.swing.begin;
  const Eigen::VectorXd expected =
      (g.kc_V_per_dps * s.ref.omega_dps.segment(b, n)).array() + g.zb_V;
  const Eigen::VectorXd lagging = s.gyro.filtered.segment(b, n);
  const double err_aligned = (s.gyro.filtered_aligned.segment(b, n) - expected).norm();
  EXPECT_LT(err_aligned, 0.05 * (lagging - expected).norm());
  EXPECT_EQ(s.gyro.filtered.size(), s.syn.input.t_s.size());
  EXPECT_EQ(s.gyro.raw_aligned.size(), s.syn.input.t_s.size());
}

TEST(GyroAlignment, WithoutCompensationNothingMoves) {
  auto spec = test::noiseless_spec();
  spec.gyros[0].delay_s = 0.004;
  CalibrationOptions opt;
  opt.compensate_delay = false;
  const auto s = test::run_steps(spec, 1, opt);
  EXPECT_EQ(s.gyro.delay_s, 0.0);
  EXPECT_EQ(s.gyro.filtered_aligned, s.gyro.filtered);
  EXPECT_EQ(s.gyro.raw_aligned, s.syn.input.gyros[0].V);
}

}  // namespace
}  // namespace gyrorig::calib
