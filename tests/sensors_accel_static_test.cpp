// The accelerometer at the static holds and on the six faces: each hold's two in-plane axes
// against the closed form (zero-g + scale x sensing vector . the rotated gravity), so their
// atan2 is the gravity angle through the sensing vectors; the axes chosen from the mounting;
// the pot's rows untouched.
#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/sensors/accel_static.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/sensors.hpp"

namespace gyrorig::sensors {
namespace {

constexpr double kRate_Hz = 2000.0;
constexpr double kG = 9.81;

// Gravity's reaction for a board whose +z points up the arm and +y along the pivot (the
// paper's mounting): at theta the board frame sees g (sin theta, 0, cos theta) rotated.
Eigen::Vector3d force(double theta_rad) {
  return kG * Eigen::Vector3d(-std::sin(theta_rad), 0.0, std::cos(theta_rad));
}

SuiteSpec spec_with_errors() {
  SuiteSpec s = paper_suite("idg300");
  s.pot_static.accelerometer = AccelTiltSpec{};
  s.logger.adc_bits = 24;  // the closed form is compared to within the ADC step
  s.board.accel.misalignment_deg = {0.7, -0.4, 1.1};
  auto& ax = s.board.accel.axes;
  ax[0].scale_V_per_g = 0.297;
  ax[0].zero_g_V = 1.508;
  ax[2].scale_V_per_g = 0.295;
  ax[2].zero_g_V = 1.521;
  for (auto& a : ax) a.noise_density_g_per_rtHz = 0.0;
  return s;
}

TEST(AccelStatic, EachHoldIsTheClosedFormOfTheRotatedGravityThroughTheSensingVectors) {
  const SuiteSpec s = spec_with_errors();
  const auto holds = record_pot_static(s, kRate_Hz, 3);
  const AccelStatic a =
      record_accel_static(s, kRate_Hz, 3, holds, force, Eigen::Vector3d::UnitY(), kG);
  ASSERT_EQ(a.tilt_axes.size(), 2u);
  EXPECT_EQ(a.tilt_axes[0].name, "idg300_accel_x");
  EXPECT_EQ(a.tilt_axes[1].name, "idg300_accel_z");
  ASSERT_EQ(a.hold_V.size(), holds.size());
  const double lsb = 3.3 / (1 << 24);
  for (std::size_t r = 0; r < holds.size(); ++r) {
    const Eigen::Vector3d f = force(holds[r].true_angle_deg / kDegPerRad) / kStandardGravity_m_s2;
    double sensed[2];
    for (std::size_t k = 0; k < 2; ++k) {
      const Accelerometer acc(s.board, a.tilt_axes[k].index, kRate_Hz);
      const double closed =
          acc.axis().zero_g_V + acc.axis().scale_V_per_g * acc.sensing_vector().dot(f);
      EXPECT_NEAR(a.hold_V[r][k], closed, lsb) << "hold " << r << " axis " << k;
      sensed[k] = acc.sensing_vector().dot(f);
    }
    // Through each axis' own zero and scale, the atan2 of the two is the gravity angle as the
    // (misaligned, cross-coupled) sensing vectors see it.
    const double from_V =
        std::atan2((a.hold_V[r][0] - 1.508) / 0.297, (a.hold_V[r][1] - 1.521) / 0.295);
    EXPECT_NEAR(from_V, std::atan2(sensed[0], sensed[1]), 1e-6);
  }
}

TEST(AccelStatic, TheSixFacesPutOneGAlongEachAxisInTurn) {
  SuiteSpec s = spec_with_errors();
  s.board.accel.misalignment_deg = {0.0, 0.0, 0.0};
  for (auto& ax : s.board.accel.axes) ax.cross_axis_pct = {0.0, 0.0, 0.0};
  s.pot_static.accelerometer->six_position_setting_std_deg = 0.0;
  const AccelStatic a = record_accel_static(s, kRate_Hz, 1, record_pot_static(s, kRate_Hz, 1),
                                            force, Eigen::Vector3d::UnitY(), kStandardGravity_m_s2);
  ASSERT_EQ(a.six_position.size(), 6u);
  ASSERT_EQ(a.axes.size(), 3u);
  for (std::size_t f = 0; f < 6; ++f) {
    const int along = static_cast<int>(f / 2);
    const double sign = f % 2 == 0 ? 1.0 : -1.0;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& axis = s.board.accel.axes[k];
      const double expected =
          axis.zero_g_V + (static_cast<int>(k) == along ? sign * axis.scale_V_per_g : 0.0);
      EXPECT_NEAR(a.six_position[f].V[k], expected, 1e-6) << a.six_position[f].position;
    }
  }
}

TEST(AccelStatic, TheSwingPlaneAxesFollowTheMounting) {
  const SuiteSpec s = paper_suite("idg300");
  const auto names = [&](const Eigen::Vector3d& pivot) {
    const auto t = tilt_axes(s, pivot);
    return t[0].name + "," + t[1].name;
  };
  EXPECT_EQ(names(Eigen::Vector3d::UnitY()), "idg300_accel_x,idg300_accel_z");
  EXPECT_EQ(names(-Eigen::Vector3d::UnitX()), "idg300_accel_y,idg300_accel_z");
  EXPECT_EQ(names(Eigen::Vector3d(0.05, 0.1, 0.99)), "idg300_accel_x,idg300_accel_y");
  SuiteSpec unlogged = s;
  unlogged.board.accel.axes[2].logged = false;
  EXPECT_THROW(tilt_axes(unlogged, Eigen::Vector3d::UnitY()), core::InputError);
}

TEST(AccelStatic, ThePotRowsDoNotMove) {
  SuiteSpec s = paper_suite("idg300");
  const auto before = record_pot_static(s, kRate_Hz, 5);
  s.pot_static.accelerometer = AccelTiltSpec{};
  const auto after = record_pot_static(s, kRate_Hz, 5);
  record_accel_static(s, kRate_Hz, 5, after, force, Eigen::Vector3d::UnitY(), kG);
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t r = 0; r < before.size(); ++r) {
    EXPECT_EQ(before[r].pot_V, after[r].pot_V);
    EXPECT_EQ(before[r].true_angle_deg, after[r].true_angle_deg);
  }
}

}  // namespace
}  // namespace gyrorig::sensors
