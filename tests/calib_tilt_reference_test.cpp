// The accelerometer as the static reference: with planted zero-g offsets, scale mismatch and
// cross-axis coupling, the six faces' calibration gives back every hold's angle, and the pot's
// slope fitted against it is the hand computation's; its common errors reach the slope's
// uncertainty; a hold that is not one (too little gravity in the plane) and a missing face are
// refused naming the file, line and column.
#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/calib/pot_static.hpp"
#include "gyrorig/calib/tilt_reference.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

constexpr double kDeg = 3.141592653589793 / 180.0;
const Eigen::Vector2d kZero(1.508, 1.521);  // planted zero-g outputs, V
// Planted sensitivities, V per g: column j is gravity along axis j (x, then z): a 0.68 %
// scale mismatch and about 1 % cross-axis.
Eigen::Matrix2d sensitivity() {
  Eigen::Matrix2d s;
  s << 0.297, 0.003, -0.0025, 0.295;
  return s;
}

// Gravity's reaction in the (x, z) plane for the paper's mounting: (-sin theta, cos theta).
Eigen::Vector2d volts_at(double theta_deg) {
  return kZero +
         sensitivity() * Eigen::Vector2d(-std::sin(theta_deg * kDeg), std::cos(theta_deg * kDeg));
}

struct Synthetic {
  PotStaticTable table;
  AccelHolds holds;
  SixPositionTable six;
};

Synthetic synthetic(double face_std_V) {
  Synthetic s;
  s.holds.columns = {"b_accel_x_V", "b_accel_z_V"};
  s.holds.axis = {0, 2};
  int line = 2;
  for (int trial = 1; trial <= 2; ++trial) {
    for (int a = -40; a <= 40; a += 10) {
      const double theta = a + 0.3 * trial;  // the held angle: the protractor was off
      s.table.trial.push_back(trial);
      s.table.angle_deg.push_back(a);
      s.table.pot_V.push_back(1.65 + 0.033 * theta);
      const Eigen::Vector2d v = volts_at(theta);
      s.holds.V.push_back({v(0), v(1)});
      s.holds.std_V.push_back({0.0, 0.0});
      s.holds.line.push_back(line++);
    }
  }
  s.six.columns = {"b_accel_x_V", "b_accel_y_V", "b_accel_z_V"};
  const char* names[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (int f = 0; f < 6; ++f) {
    Eigen::Vector2d g(0.0, 0.0);
    if (f < 2) g(0) = f == 0 ? 1.0 : -1.0;
    if (f >= 4) g(1) = f == 4 ? 1.0 : -1.0;
    const Eigen::Vector2d v = kZero + sensitivity() * g;
    s.six.position.push_back(names[f]);
    s.six.samples.push_back(100);
    s.six.V.push_back({v(0), 1.5, v(1)});
    s.six.std_V.push_back({face_std_V, face_std_V, face_std_V});
    s.six.line.push_back(f + 2);
  }
  return s;
}

TEST(TiltReference, HandednessFollowsThePivotAxis) {
  EXPECT_EQ(tilt_handedness(0, 2, 1, 1), 1);  // the paper's mounting: +y on the pivot
  EXPECT_EQ(tilt_handedness(0, 2, 1, -1), -1);
  EXPECT_EQ(tilt_handedness(1, 2, 0, 1), -1);  // e_y x e_z = +e_x: the angle falls
  EXPECT_EQ(tilt_handedness(0, 1, 1, 1), 0);   // the pivot in the plane: not a swing plane
}

TEST(TiltReference, TheFacesUndoPlantedOffsetScaleAndCrossAxisSoTheSlopeIsTheHandComputation) {
  Synthetic s = synthetic(0.0);
  const TiltReference t = tilt_reference(s.holds, s.six, 1, s.table.angle_deg, 0.0);
  // Hand computation: the held angles are the set ones + 0.3 trial; the calibrated angles
  // are those to rounding, moved by one common offset (mean of the set angles: 0).
  double mean_true = 0.0;
  for (std::size_t i = 0; i < t.angle_deg.size(); ++i)
    mean_true += (s.table.angle_deg[i] + 0.3 * s.table.trial[i]) / 18.0;
  for (std::size_t i = 0; i < t.angle_deg.size(); ++i) {
    EXPECT_NEAR(t.angle_deg[i], s.table.angle_deg[i] + 0.3 * s.table.trial[i] - mean_true, 1e-9);
    EXPECT_NEAR(t.in_plane_g[i], 1.0, 1e-12);
  }
  EXPECT_NEAR(t.zero_g_V[1], 1.521, 1e-12);
  EXPECT_NEAR(t.scale_mismatch_pct, 100.0 * (0.295 / 0.297 - 1.0), 1e-9);
  s.table.reference_angle_deg = t.angle_deg;
  s.table.reference = "accelerometer";
  const PotFit fit = fit_pot_static(s.table, 1);
  EXPECT_NEAR(fit.slope_V_per_deg, 0.033, 1e-12);
  // Nominal 1.5 V and 0.3 V/g with no pre-calibration: the z axis' 21 mV offset alone
  // (0.07 g) moves the slope by about 7 %, the mismatch by 0.7 %.
  std::vector<double> naive;
  for (const auto& v : s.holds.V)
    naive.push_back(std::atan2((v[1] - 1.5) / 0.3, (v[0] - 1.5) / 0.3) / kDeg);
  s.table.reference_angle_deg = naive;
  EXPECT_GT(std::abs(fit_pot_static(s.table, 1).slope_V_per_deg / 0.033 - 1.0), 0.03);
}

TEST(TiltReference, AFaceSetAskewMovesNoZeroBecauseEachZeroComesFromItsOwnFaces) {
  // The board tilted 0.3 deg on both x faces: the z axis, level there, reads g sin(0.3 deg)
  // more on each; averaged into z's zero (as all four faces once were), that 0.0052 g would
  // move the slope by about 0.5 %.
  Synthetic s = synthetic(0.0);
  for (int f = 0; f < 2; ++f)
    s.six.V[static_cast<std::size_t>(f)][2] += 0.295 * std::sin(0.3 * kDeg);
  const TiltReference t = tilt_reference(s.holds, s.six, 1, s.table.angle_deg, 0.0);
  EXPECT_NEAR(t.zero_g_V[1], 1.521, 1e-12);
  s.table.reference_angle_deg = t.angle_deg;
  EXPECT_NEAR(fit_pot_static(s.table, 1).slope_V_per_deg / 0.033 - 1.0, 0.0, 1e-4);
}

TEST(TiltReference, TheFacesNoiseReachesTheSlopeUncertaintyInProportion) {
  auto systematic_rel = [](double face_std_V) {
    Synthetic s = synthetic(face_std_V);
    const TiltReference t = tilt_reference(s.holds, s.six, 1, s.table.angle_deg, 0.0);
    s.table.reference_angle_deg = t.angle_deg;
    s.table.reference_systematic_deg = t.systematic_deg;
    const PotFit fit = fit_pot_static(s.table, 1);
    EXPECT_NEAR(fit.slope_std_error_V_per_deg, fit.slope_systematic_std_V_per_deg, 1e-15);
    return fit.slope_systematic_std_V_per_deg / fit.slope_V_per_deg;
  };
  EXPECT_EQ(systematic_rel(0.0), 0.0);
  // Hand computation: the z axis' zero from its two faces has sd 1e-3 / sqrt(100) / sqrt(2) V,
  // 2.40e-4 g, which at gravity along z moves the slope by as much; the x axis' zero and the
  // sensitivities add less over +-40 deg.
  const double r = systematic_rel(1e-3);
  EXPECT_GT(r, 2.0e-4);
  EXPECT_LT(r, 4.0e-4);
  EXPECT_NEAR(systematic_rel(2e-3) / r, 2.0, 1e-3);
}

// Correlated samples: a face's mean is known to std / sqrt(samples / tau), so a noise
// correlation time of 4 samples doubles every systematic term; the y column's tau (not a tilt
// axis) changes nothing, and the two tilt axes' taus are reported.
TEST(TiltReference, CorrelatedFaceNoiseWidensTheCommonErrorsBySqrtTau) {
  Synthetic s = synthetic(1e-3);
  const TiltReference white = tilt_reference(s.holds, s.six, 1, s.table.angle_deg, 0.0);
  s.six.tau_samples = {4.0, 100.0, 4.0};
  const TiltReference red = tilt_reference(s.holds, s.six, 1, s.table.angle_deg, 0.0);
  ASSERT_EQ(red.systematic_deg.cols(), white.systematic_deg.cols());
  // Each term is a one-sided difference of the angles at a face moved by its sd (3e-4 g here):
  // linear to a part in 10^3, the angles' curvature over that step.
  EXPECT_NEAR((red.systematic_deg - 2.0 * white.systematic_deg).norm(), 0.0,
              1e-3 * white.systematic_deg.norm());
  EXPECT_EQ(red.noise_correlation_samples[0], 4.0);
  EXPECT_EQ(red.noise_correlation_samples[1], 4.0);
  EXPECT_EQ(white.noise_correlation_samples[0], 1.0);
  for (std::size_t i = 0; i < red.angle_deg.size(); ++i)
    EXPECT_EQ(red.angle_deg[i], white.angle_deg[i]);  // the angles themselves do not move
}

TEST(TiltReference, AHoldWithLittleGravityInThePlaneIsRefusedByItsLine) {
  Synthetic s = synthetic(0.0);
  s.holds.V[4] = {kZero(0) + 0.03, kZero(1) + 0.05};  // 0.2 g: not still, or other axes
  try {
    tilt_reference(s.holds, s.six, 1, s.table.angle_deg, 0.0);
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().line, 6);
    EXPECT_EQ(e.where().key, "b_accel_x_V");
    EXPECT_NE(std::string(e.what()).find("0.5 g"), std::string::npos) << e.what();
  }
  s = synthetic(0.0);
  s.holds.V[2][1] = std::nan("");
  EXPECT_THROW(tilt_reference(s.holds, s.six, 1, s.table.angle_deg, 0.0), core::InputError);
}

TEST(TiltReference, AMissingFaceIsRefused) {
  Synthetic s = synthetic(0.0);
  s.six.position[5] = "+y";
  EXPECT_THROW(tilt_reference(s.holds, s.six, 1, s.table.angle_deg, 0.0), core::InputError);
}

}  // namespace
}  // namespace gyrorig::calib
