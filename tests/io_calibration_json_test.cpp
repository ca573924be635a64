#include "gyrorig/io/calibration_json.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/calib/method_scales.hpp"

namespace gyrorig::io {
namespace {

// A result of one gyro, with only what the writer needs to walk it.
calib::CalibrationResult one_gyro_result() {
  calib::CalibrationResult r;
  r.t_s = Eigen::VectorXd::LinSpaced(4, 0.0, 0.015);
  r.swing_begin = 0;
  r.swing_end = 4;
  calib::GyroCalibration g;
  g.name = "idg300_gyro_y";
  g.cramer_rao.kc_sd_V_per_dps = 4.0e-8;
  g.cramer_rao.kc_sd_rel = 2.0e-5;
  g.cramer_rao.noise_V = 1.1e-3;
  g.cramer_rao.rate_rms_dps = 61.5;
  g.cramer_rao.samples = 13000;
  r.gyros.push_back(g);
  return r;
}

TEST(CalibrationJson, EachGyroCarriesItsCramerRaoBoundInPercent) {
  CalibrationSources src;
  src.gyro_columns = {"gyro_y_V"};
  const auto j = calibration_json(src, one_gyro_result(), calib::CalibrationOptions{});
  const auto& b = j.at("gyros").at("idg300_gyro_y").at("cramer_rao");
  EXPECT_EQ(b.at("kc_sd_V_per_dps").get<double>(), 4.0e-8);
  EXPECT_NEAR(b.at("kc_sd_pct").get<double>(), 2.0e-3, 1e-18);
  EXPECT_EQ(b.at("noise_V").get<double>(), 1.1e-3);
  EXPECT_EQ(b.at("rate_rms_dps").get<double>(), 61.5);
  EXPECT_EQ(b.at("samples").get<long>(), 13000);
  EXPECT_NE(b.at("assumes").get<std::string>().find("white"), std::string::npos);
}

TEST(CalibrationJson, EachMethodsKcIsWrittenUnderTheListsName) {
  auto r = one_gyro_result();
  double v = 0.0019;
  for (const auto& [method, e] : calib::method_scales(r.gyros[0])) e->value = (v += 1e-6);
  r.gyros[0].anharmonic_fit.estimated = true;
  CalibrationSources src;
  src.gyro_columns = {"gyro_y_V"};
  const auto j = calibration_json(src, r, calib::CalibrationOptions{});
  const auto& s = j.at("gyros").at("idg300_gyro_y").at("scale_V_per_dps");
  for (const auto& [method, e] : calib::method_scales(r.gyros[0])) {
    EXPECT_EQ(s.at(method).at("value").get<double>(), e->value) << method;
  }
}

TEST(CalibrationJson, ANonFiniteBoundIsNull) {
  auto r = one_gyro_result();
  r.gyros[0].cramer_rao.kc_sd_rel = std::nan("");
  CalibrationSources src;
  src.gyro_columns = {"gyro_y_V"};
  const auto j = calibration_json(src, r, calib::CalibrationOptions{});
  EXPECT_TRUE(j.at("gyros").at("idg300_gyro_y").at("cramer_rao").at("kc_sd_pct").is_null());
}

TEST(CalibrationJson, TheAnharmonicKcOrTheReasonItIsAbsent) {
  auto r = one_gyro_result();
  CalibrationSources src;
  src.gyro_columns = {"gyro_y_V"};
  r.gyros[0].anharmonic_fit.absent_reason = "only 3 half swings (10 needed)";
  auto j = calibration_json(src, r, calib::CalibrationOptions{});
  const auto& absent = j.at("gyros").at("idg300_gyro_y").at("scale_V_per_dps").at("anharmonic");
  EXPECT_TRUE(absent.at("value").is_null());
  EXPECT_TRUE(absent.at("omega0_rad_s").is_null());
  EXPECT_EQ(absent.at("absent_reason").get<std::string>(), "only 3 half swings (10 needed)");
  calib::AnharmonicFit& f = r.gyros[0].anharmonic_fit;
  f.estimated = true;
  f.omega0_rad_s = 4.78;
  f.half_swings = 68;
  f.amplitude_min_deg = 4.4;
  f.amplitude_max_deg = 38.2;
  r.gyros[0].anharmonic.value = 0.0019;
  r.gyros[0].anharmonic.ci95_lo = 0.00189;
  r.gyros[0].anharmonic.ci95_hi = 0.00191;
  j = calibration_json(src, r, calib::CalibrationOptions{});
  const auto& a = j.at("gyros").at("idg300_gyro_y").at("scale_V_per_dps").at("anharmonic");
  EXPECT_EQ(a.at("value").get<double>(), 0.0019);
  EXPECT_TRUE(a.at("absent_reason").is_null());
  EXPECT_EQ(a.at("half_swings").get<long>(), 68);
  EXPECT_EQ(a.at("omega0_rad_s").get<double>(), 4.78);
  EXPECT_EQ(a.at("amplitude_range_deg").at(1).get<double>(), 38.2);
}

TEST(CalibrationJson, TheAnharmonicLossesOrWhyTheyAreMissing) {
  auto r = one_gyro_result();
  CalibrationSources src;
  src.gyro_columns = {"gyro_y_V"};
  calib::AnharmonicFit& f = r.gyros[0].anharmonic_fit;
  f.estimated = true;
  f.losses_absent_reason = "the fit with the losses did not converge";
  auto j = calibration_json(src, r, calib::CalibrationOptions{});
  const auto& none = j.at("gyros").at("idg300_gyro_y").at("scale_V_per_dps").at("anharmonic");
  EXPECT_TRUE(none.at("losses").is_null());
  EXPECT_EQ(none.at("losses_absent_reason"), "the fit with the losses did not converge");
  f.losses_absent_reason.clear();
  f.losses_corrected = true;
  f.loss_zeta = 0.0088;
  f.loss_coulomb_deg = 0.0192;
  f.loss_drag_per_rad = 1.53e-3;
  f.loss_drag_std_error_per_rad = std::nan("");  // never a NaN in the file: null
  f.losses_shift_rel = 4e-4;
  f.losses_rel_std = 7e-5;
  j = calibration_json(src, r, calib::CalibrationOptions{});
  const auto& a = j.at("gyros").at("idg300_gyro_y").at("scale_V_per_dps").at("anharmonic");
  const auto& l = a.at("losses");
  EXPECT_TRUE(a.at("losses_absent_reason").is_null());
  EXPECT_EQ(l.at("zeta").get<double>(), 0.0088);
  EXPECT_EQ(l.at("coulomb_deg").get<double>(), 0.0192);
  EXPECT_EQ(l.at("drag_per_rad").get<double>(), 1.53e-3);
  EXPECT_TRUE(l.at("drag_std_error_per_rad").is_null());
  EXPECT_DOUBLE_EQ(l.at("kc_shift_pct").get<double>(), 0.04);
  EXPECT_DOUBLE_EQ(l.at("std_pct").get<double>(), 0.007);
}

TEST(CalibrationJson, EveryReferenceAtOnceWithItsPartsWeightsAndAgreement) {
  auto r = one_gyro_result();
  r.combined.push_back(calib::combine_references(
      {{"potentiometer", 1.90e-3, 1e-6, 4e-6, 30.0}, {"encoder", 1.91e-3, 1e-6, 1e-6, 50.0}}));
  CalibrationSources src;
  src.gyro_columns = {"gyro_y_V"};
  const auto j = calibration_json(src, r, calib::CalibrationOptions{});
  const auto& c = j.at("gyros").at("idg300_gyro_y").at("all_references");
  EXPECT_EQ(c.at("method"), "least_squares");
  EXPECT_EQ(c.at("kc_V_per_dps").at("value").get<double>(), r.combined[0].kc_V_per_dps.value);
  ASSERT_EQ(c.at("references").size(), 2u);
  EXPECT_EQ(c.at("references")[1].at("reference"), "encoder");
  EXPECT_EQ(c.at("references")[1].at("u_own_V_per_dps").get<double>(), 1e-6);
  EXPECT_NEAR(c.at("references")[0].at("weight").get<double>() +
                  c.at("references")[1].at("weight").get<double>(),
              1.0, 1e-12);
  // 1e-5 apart against sqrt(16 + 1) e-6: E_n = -1.21, flagged.
  EXPECT_NEAR(c.at("agreement")[0].at("normalized_error").get<double>(),
              -1e-5 / (2 * std::sqrt(17e-12)), 1e-9);
  EXPECT_TRUE(c.at("agreement")[0].at("disagree").get<bool>());
  EXPECT_FALSE(c.at("consistent").get<bool>());
  EXPECT_EQ(c.at("chi_square_dof").get<int>(), 1);
  // Without a combination the gyro has no such block.
  EXPECT_FALSE(calibration_json(src, one_gyro_result(), calib::CalibrationOptions{})
                   .at("gyros")
                   .at("idg300_gyro_y")
                   .contains("all_references"));
}

}  // namespace
}  // namespace gyrorig::io
