// The presets carry the datasheet values of shared/datasheets.md.
#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::sensors {
namespace {

TEST(Presets, Idg300) {
  const GyroSpec g = gyro_preset("IDG-300", 3.0);
  ASSERT_EQ(g.axes.size(), 2u);
  for (const auto& a : g.axes) {
    EXPECT_DOUBLE_EQ(a.nominal_scale_V_per_dps, 0.002);
    EXPECT_DOUBLE_EQ(a.scale_V_per_dps, 0.002);
    EXPECT_DOUBLE_EQ(a.nominal_zero_rate_V, 1.5);
    EXPECT_DOUBLE_EQ(a.full_scale_dps, 500.0);
    EXPECT_DOUBLE_EQ(a.nonlinearity_pct_fs, 1.0);
    EXPECT_EQ(a.lpf.corner_Hz, 140.0);
    EXPECT_TRUE(a.logged);
  }
  EXPECT_EQ(g.axes[0].output, "x");
  EXPECT_EQ(g.axes[1].output, "y");
  EXPECT_EQ(g.axes[1].sense_axis, 1);
}

TEST(Presets, Idg500WithItsAmplifiedOutputs) {
  const GyroSpec g = gyro_preset("IDG-500", 3.0);
  ASSERT_EQ(g.axes.size(), 4u);
  EXPECT_EQ(g.axes[2].output, "x45");
  EXPECT_EQ(g.axes[3].output, "y45");
  EXPECT_EQ(g.axes[3].sense_axis, 1);
  for (int i = 0; i < 4; ++i) {
    const auto& a = g.axes[static_cast<std::size_t>(i)];
    EXPECT_DOUBLE_EQ(a.nominal_zero_rate_V, 1.35);
    EXPECT_DOUBLE_EQ(a.nominal_scale_V_per_dps, i < 2 ? 0.002 : 0.0091);
    EXPECT_DOUBLE_EQ(a.full_scale_dps, i < 2 ? 500.0 : 110.0);
    EXPECT_EQ(a.logged, i < 2);
  }
}

TEST(Presets, Accelerometers) {
  const AccelSpec a330 = accel_preset("ADXL330", 3.0), a335 = accel_preset("ADXL335", 3.0);
  EXPECT_DOUBLE_EQ(a330.axes[0].nominal_scale_V_per_g, 0.3);
  EXPECT_DOUBLE_EQ(a330.axes[2].nominal_zero_g_V, 1.5);
  EXPECT_DOUBLE_EQ(a330.axes[0].range_g, 3.6);
  // One-sided datasheet densities D become D / sqrt(2) in the Allan convention.
  EXPECT_NEAR(a330.axes[0].noise_density_g_per_rtHz * std::sqrt(2.0), 280e-6, 1e-12);
  EXPECT_NEAR(a330.axes[2].noise_density_g_per_rtHz * std::sqrt(2.0), 350e-6, 1e-12);
  EXPECT_NEAR(a335.axes[1].noise_density_g_per_rtHz * std::sqrt(2.0), 150e-6, 1e-12);
}

TEST(Presets, UnknownPresetIsNamed) {
  try {
    gyro_preset("IDG-650", 3.0);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "board.gyro.preset: unknown gyro preset 'IDG-650' (known: IDG-300, IDG-500)");
  }
  EXPECT_THROW(accel_preset("ADXL345", 3.0), core::InputError);
}

TEST(Presets, BoardNamesImplyTheirParts) {
  EXPECT_EQ(default_gyro_part("idg500"), "IDG-500");
  EXPECT_EQ(default_accel_part("idg500_b"), "ADXL335");
  EXPECT_EQ(default_gyro_part("idg300"), "IDG-300");
  EXPECT_EQ(default_accel_part("mine"), "ADXL330");
}

TEST(Presets, PaperSuiteIsValidAtTheDefaultInternalRate) {
  for (const char* board : {"idg300", "idg500"}) {
    const SuiteSpec s = paper_suite(board);
    EXPECT_NO_THROW(validate(s, 2000.0)) << board;
    EXPECT_DOUBLE_EQ(s.logger.sample_rate_Hz, 200.0);
    EXPECT_EQ(s.pot_static.trials, 5);
  }
}

}  // namespace
}  // namespace gyrorig::sensors
