// The accelerometer: ideal transfer, ratiometric presets, range clipping, misalignment and
// cross-axis at exactly their fractions, and its white-noise level.
#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/core/error.hpp"
#include "support/sensors_fixtures.hpp"

namespace gyrorig::sensors {
namespace {

constexpr double kG = kStandardGravity_m_s2;

BoardSpec ideal_board(const std::string& name = "idg300") {
  return make_ideal(paper_suite(name)).board;
}

TEST(Accelerometer, IdealOutputIsTheIdealTransfer) {
  const BoardSpec b = ideal_board();
  const MotionTruth m = testing::swing_motion({});
  for (int i = 0; i < 3; ++i) {
    const Accelerometer a(b, i, 2000.0);
    const Eigen::VectorXd v = a.measure(m, 1).V, ideal = a.ideal_V(m);
    EXPECT_LT((v - ideal).cwiseAbs().maxCoeff(), 1e-14) << i;
    for (Eigen::Index k = 0; k < m.t_s.size(); k += 999) {
      EXPECT_NEAR(ideal[k], 1.5 + 0.3 * m.f_I_m_s2(k, i) / kG, 1e-12);
    }
  }
  // Held at -40 deg, the board's z (up the arm) reads the fixture's 9.81 m/s^2 times cos 40.
  EXPECT_NEAR(Accelerometer(b, 2, 2000.0).ideal_V(m)[0],
              1.5 + 0.3 * 9.81 / kG * std::cos(40 * core::kPi / 180), 1e-12);
}

TEST(Accelerometer, PresetsAreRatiometric) {
  const AccelSpec a = accel_preset("ADXL335", 3.3);
  ASSERT_EQ(a.axes.size(), 3u);
  EXPECT_NEAR(a.axes[0].nominal_scale_V_per_g, 0.33, 1e-15);
  EXPECT_NEAR(a.axes[0].nominal_zero_g_V, 1.65, 1e-15);
}

TEST(Accelerometer, ClipsAtItsRange) {
  BoardSpec b = ideal_board();
  b.accel.axes[0].range_g = 3.6;
  const Accelerometer a(b, 0, 1000.0);
  const auto out = a.measure(testing::static_motion(1000.0, 0.1, {5 * kG, 0, 0}), 1);
  EXPECT_NEAR(out.V[50], 1.5 + 0.3 * 3.6, 1e-12);
}

TEST(Accelerometer, CrossAxisAndMisalignmentAtTheirFractions) {
  BoardSpec b = ideal_board();
  b.accel.axes[0].cross_axis_pct = {0.0, 0.8, 0.0};
  const auto m = testing::static_motion(1000.0, 0.1, {0.0, 2 * kG, 0.0});
  EXPECT_NEAR(Accelerometer(b, 0, 1000.0).measure(m, 1).V[10] - 1.5, 0.3 * 2 * 0.008, 1e-12);
  b = ideal_board();
  b.accel.misalignment_deg = {0.0, 0.0, 3.0};  // x leans +sin(3 deg) towards y
  EXPECT_NEAR(Accelerometer(b, 0, 1000.0).measure(m, 1).V[10] - 1.5,
              0.3 * 2 * std::sin(3 * core::kPi / 180), 1e-12);
}

TEST(Accelerometer, WhiteNoiseLevel) {
  BoardSpec b = ideal_board();
  b.accel.axes[1].noise_density_g_per_rtHz = 2e-4;
  const double fs = 2000.0;
  const auto v = Accelerometer(b, 1, fs).measure(testing::static_motion(fs, 100.0), 4).V;
  const double var = (v.array() - v.mean()).square().mean();
  const double want = std::pow(0.3 * 2e-4, 2) * fs;  // (scale N)^2 fs, unfiltered
  EXPECT_NEAR(var / want, 1.0, 5 * std::sqrt(2.0 / 200001.0));
}

TEST(Accelerometer, RejectsBadParameters) {
  BoardSpec b = ideal_board();
  b.accel.axes[2].noise_density_g_per_rtHz = -1.0;
  EXPECT_THROW(Accelerometer(b, 2, 1000.0), core::InputError);
  b = ideal_board();
  b.accel.axes[2].range_g = 0.0;
  EXPECT_THROW(Accelerometer(b, 2, 1000.0), core::InputError);
  b = ideal_board();
  b.accel.axes[0].lpf = {1, 600.0};
  EXPECT_THROW(Accelerometer(b, 0, 1000.0), core::InputError);
}

}  // namespace
}  // namespace gyrorig::sensors
