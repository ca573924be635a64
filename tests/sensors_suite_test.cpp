// The whole suite on a swing: ideal channels equal their ideal transfers up to the ADC step
// and the recorded rate gives back theta dot; determinism (same seed identical, another seed
// different, a new sensor leaves the others' samples unchanged); rest periods; the static
// potentiometer calibration.
#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"
#include "gyrorig/sensors/data_logger.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sensors/suite.hpp"
#include "support/sensors_fixtures.hpp"

namespace gyrorig::sensors {
namespace {

Eigen::Index column(const SuiteRecording& r, const std::string& name) {
  for (std::size_t i = 0; i < r.channels.size(); ++i) {
    if (r.channels[i].name == name) return static_cast<Eigen::Index>(i);
  }
  ADD_FAILURE() << "no channel " << name;
  return 0;
}

TEST(Suite, ChannelsAndTheirMultiplexSlots) {
  SuiteSpec s = paper_suite("idg500");
  auto names = [](const std::vector<ChannelPlan>& c) {
    std::string out;
    for (const auto& p : c) out += p.name + ":" + std::to_string(p.slot) + " ";
    return out;
  };
  EXPECT_EQ(names(logged_channels(s)),
            "pot:0 idg500_gyro_x:1 idg500_gyro_y:2 idg500_accel_x:5 idg500_accel_y:6 "
            "idg500_accel_z:7 ");
  s.board.gyro.axes[3].logged = true;
  EXPECT_EQ(names(logged_channels(s)),
            "pot:0 idg500_gyro_x:1 idg500_gyro_y:2 idg500_gyro_y45:4 idg500_accel_x:5 "
            "idg500_accel_y:6 idg500_accel_z:7 ");
}

TEST(Suite, IdealChannelsAreTheirIdealTransfersAndRateGivesThetaDot) {
  SuiteSpec s = make_ideal(paper_suite("idg300"));
  s.board.gyro.axes[1].scale_V_per_dps = 0.0019;
  s.board.gyro.axes[1].zero_rate_V = 1.52;
  const testing::Swing w;
  const MotionTruth m = testing::swing_motion(w);
  const SuiteRecording r = record_suite(s, m, 7);
  const double lsb = r.lsb_V;
  ASSERT_EQ(r.t_s.size(), 2401);  // 12 s at 200 Hz
  ASSERT_EQ(r.V.cols(), 6);
  const Potentiometer pot(s.potentiometer, s.opamp, m.rate_Hz);
  const RateGyro gy(s.board, 1, m.rate_Hz);
  const Accelerometer az(s.board, 2, m.rate_Hz);
  const Eigen::VectorXd gy_ideal = gy.ideal_V(m), az_ideal = az.ideal_V(m);
  double worst_rate_dps = 0.0;
  for (Eigen::Index n = 0; n < r.t_s.size(); ++n) {
    const Eigen::Index k = 10 * n;  // logger instants fall on every 10th internal sample
    // Half a step of rounding, plus the representation of the products.
    EXPECT_LE(std::fabs(r.V(n, column(r, "pot")) - pot.ideal_V(m.theta_rad[k])), 0.5 * lsb + 1e-12);
    EXPECT_LE(std::fabs(r.V(n, column(r, "idg300_gyro_y")) - gy_ideal[k]), 0.5 * lsb + 1e-12);
    EXPECT_LE(std::fabs(r.V(n, column(r, "idg300_accel_z")) - az_ideal[k]), 0.5 * lsb + 1e-12);
    // The lab's reconstruction: (V - zero) / scale is theta dot (board y on the pivot axis).
    const double rate = (r.V(n, column(r, "idg300_gyro_y")) - 1.52) / 0.0019;
    const double truth = testing::swing_rate_rad_s(w, r.t_s[n]) * kDegPerRad;
    worst_rate_dps = std::max(worst_rate_dps, std::fabs(rate - truth));
  }
  EXPECT_LE(worst_rate_dps, 0.5 * lsb / 0.0019 + 1e-9);  // 0.21 deg/s: half a step
  // The x gyro sees no rate at all: it sits at its zero-rate output's grid point.
  EXPECT_LE((r.V.col(column(r, "idg300_gyro_x")).array() - 1.5).abs().maxCoeff(), 0.5 * lsb);
}

TEST(Suite, SameSeedIdenticalOtherSeedDifferent) {
  const SuiteSpec s = paper_suite("idg300");
  const MotionTruth m = testing::swing_motion({});
  const SuiteRecording a = record_suite(s, m, 11), b = record_suite(s, m, 11),
                       c = record_suite(s, m, 12);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.t_s, b.t_s);
  for (Eigen::Index j = 0; j < a.V.cols(); ++j) {
    EXPECT_NE(a.V.col(j), c.V.col(j)) << a.channels[static_cast<std::size_t>(j)].name;
  }
}

TEST(Suite, ANewSensorLeavesTheOthersSamplesUnchanged) {
  SuiteSpec s = paper_suite("idg500");
  const MotionTruth m = testing::swing_motion({});
  const SuiteRecording before = record_suite(s, m, 5);
  s.board.gyro.axes[2].logged = true;  // add x45
  const SuiteRecording after = record_suite(s, m, 5);
  ASSERT_EQ(after.channels.size(), before.channels.size() + 1);
  for (std::size_t i = 0; i < before.channels.size(); ++i) {
    const auto& name = before.channels[i].name;
    EXPECT_EQ(before.V.col(static_cast<Eigen::Index>(i)), after.V.col(column(after, name))) << name;
  }
}

TEST(Suite, RestPeriodsBeforeReleaseAndAfterAStop) {
  SuiteSpec s = paper_suite("idg300");
  testing::Swing w;
  w.decay_s = 1e9;  // swings on undamped ...
  MotionTruth m = testing::swing_motion(w);
  // ... until stopped dead at 8 s (rates below 0.05 deg/s count as stopped).
  for (Eigen::Index k = 16000; k < m.t_s.size(); ++k) m.w_I_rad_s.row(k).setZero();
  const SuiteRecording r = record_suite(s, m, 1);
  ASSERT_EQ(r.rest_periods.size(), 2u);
  const DataLogger logger(s.logger, m.rate_Hz);
  EXPECT_NEAR(r.release_t_s, logger.logger_time_s(2.0), 1e-15);
  EXPECT_EQ(r.rest_periods[0].start_s, 0.0);
  // Margin: 0.1 s plus five time constants of the slowest filter (the 50 Hz accelerometers).
  const double margin = 0.1 + 5.0 / (2 * core::kPi * 50.0);
  EXPECT_NEAR(r.rest_periods[0].end_s, r.release_t_s - margin, 1e-12);
  EXPECT_EQ(r.rest_periods[0].what, "held at the stopper");
  EXPECT_NEAR(r.rest_periods[1].start_s, logger.logger_time_s(8.0) + margin, 1e-12);
  EXPECT_EQ(r.rest_periods[1].end_s, r.t_s[r.t_s.size() - 1]);
  // A swing that never stops has only the first.
  EXPECT_EQ(record_suite(s, testing::swing_motion({}), 1).rest_periods.size(), 1u);
}

TEST(Suite, GyroDriftIsReported) {
  const SuiteSpec s = paper_suite("idg300");
  const SuiteRecording r = record_suite(s, testing::swing_motion({}), 3);
  const auto y = static_cast<std::size_t>(column(r, "idg300_gyro_y"));
  EXPECT_NE(r.drift_mean[y], 0.0);
  EXPECT_NE(r.rest_drift_mean[y], 0.0);
  // Bias instability 0.03 deg/s: its means stay within a few times that.
  EXPECT_LT(std::fabs(r.drift_mean[y]), 0.2);
  EXPECT_EQ(r.drift_mean[0], 0.0);  // the pot has no slow drift
}

TEST(Suite, PotStaticCalibration) {
  SuiteSpec s = paper_suite("idg300");
  const auto rows = record_pot_static(s, 2000.0, 9);
  ASSERT_EQ(rows.size(), 45u);
  EXPECT_EQ(rows.front().trial, 1);
  EXPECT_EQ(rows.back().trial, 5);
  EXPECT_EQ(rows[8].angle_deg, 40.0);
  const Potentiometer pot(s.potentiometer, s.opamp, 2000.0);
  double spread = 0.0;
  for (const auto& row : rows) {
    // The hold's mean is the true transfer at the angle actually held: the output noise
    // (~0.2 mV rms) averaged over 400 samples and rounding to 0.8 mV steps leave < 1 mV.
    EXPECT_NEAR(row.pot_V, pot.static_V(row.true_angle_deg * core::kPi / 180), 1e-3);
    EXPECT_LT(row.pot_std_V, 2e-3);
    spread = std::max(spread, std::fabs(row.true_angle_deg - row.angle_deg));
  }
  EXPECT_GT(spread, 0.0);
  EXPECT_LT(spread, 5 * 0.25);  // the setting error, 0.25 deg rms, over 45 holds
  // Without a setting error every trial holds the same angle.
  s.pot_static.angle_setting_std_deg = 0.0;
  const auto exact = record_pot_static(s, 2000.0, 9);
  ASSERT_EQ(exact.size(), rows.size());  // the same 45 holds, so the loop checks each
  for (const auto& row : exact) {
    EXPECT_EQ(row.true_angle_deg, row.angle_deg);
  }
}

TEST(Suite, RejectsBadMotionAndParameters) {
  SuiteSpec s = paper_suite();
  MotionTruth m = testing::swing_motion({});
  m.theta_rad.resize(10);
  EXPECT_THROW(record_suite(s, m, 1), core::InputError);
  m = testing::swing_motion({});
  s.logger.adc_bits = 0;
  EXPECT_THROW(record_suite(s, m, 1), core::InputError);
}

}  // namespace
}  // namespace gyrorig::sensors
