#include "gyrorig/calib/verdict.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyrorig::calib {
namespace {

ScaleEstimate kc(double v, double half) {
  ScaleEstimate e;
  e.value = v;
  e.ci95_lo = v - half;
  e.ci95_hi = v + half;
  return e;
}

const GyroDatasheet kSheet{"IDG-300", 0.002, 10.0, 1.5, 500.0};

TEST(Verdict, ThePapersTwoBoards) {
  Estimate zb;
  zb.value = 1.52;
  const Verdict v300 = judge(kc(0.0019, 0.00002), zb, kSheet);
  EXPECT_EQ(core::to_string(v300.verdict), "in_spec");
  EXPECT_EQ(core::to_string(v300.polarity), "normal");
  EXPECT_NEAR(v300.scale_deviation_pct, -5.0, 1e-9);
  EXPECT_NEAR(v300.zero_bias_deviation_V, 0.02, 1e-12);
  EXPECT_NEAR(v300.zero_bias_deviation_dps, 0.02 / 0.0019, 1e-9);
  const Verdict v500 = judge(kc(-0.00083, 0.00001), zb, kSheet);
  EXPECT_EQ(core::to_string(v500.verdict), "out_of_spec");
  EXPECT_EQ(core::to_string(v500.polarity), "inverted");
  EXPECT_NEAR(v500.scale_deviation_pct, -58.5, 1e-9);
  EXPECT_NE(v500.reason.find("inverted"), std::string::npos);
}

// Above the band as well as below it (issue 9: dropping the band's upper limit survived
// every test): 20 % over the datasheet is out of spec, its edge inconclusive, whatever the sign.
TEST(Verdict, AboveTheBandIsOutOfSpec) {
  Estimate zb;
  zb.value = 1.5;
  EXPECT_EQ(judge(kc(0.0024, 0.00002), zb, kSheet).verdict, core::Verdict::kOutOfSpec);
  EXPECT_EQ(judge(kc(-0.0024, 0.00002), zb, kSheet).verdict, core::Verdict::kOutOfSpec);
  EXPECT_EQ(judge(kc(0.00219, 0.00002), zb, kSheet).verdict, core::Verdict::kInconclusive);
  EXPECT_EQ(judge(kc(0.00217, 0.00002), zb, kSheet).verdict, core::Verdict::kInSpec);
}

// An interval that straddles zero says nothing about |Kc|'s lower end: never in spec.
TEST(Verdict, AnIntervalAcrossZeroIsNotInSpec) {
  Estimate zb;
  zb.value = 1.5;
  const Verdict v = judge(kc(0.0019, 0.0025), zb, kSheet);  // -0.0006 .. 0.0044
  EXPECT_NE(v.verdict, core::Verdict::kInSpec);
  EXPECT_EQ(v.verdict, core::Verdict::kInconclusive);
}

TEST(Verdict, IntervalAcrossTheToleranceEdgeIsInconclusive) {
  Estimate zb;
  zb.value = 1.5;
  EXPECT_EQ(core::to_string(judge(kc(0.00181, 0.00002), zb, kSheet).verdict),
            "inconclusive");  // 1.79..1.83 vs 1.8
  EXPECT_EQ(core::to_string(judge(kc(0.00175, 0.00002), zb, kSheet).verdict), "out_of_spec");
  EXPECT_EQ(core::to_string(judge(kc(-0.0021, 0.00002), zb, kSheet).verdict),
            "in_spec");  // magnitude in spec
}

TEST(Verdict, NoDatasheet) {
  Estimate zb;
  zb.value = 1.5;
  const Verdict v = judge(kc(0.002, 0.0001), zb, GyroDatasheet{});
  EXPECT_EQ(core::to_string(v.verdict), "no_datasheet");
  EXPECT_EQ(core::to_string(v.polarity), "unknown");
  GyroDatasheet no_tol = kSheet;
  no_tol.scale_tolerance_pct = std::nan("");
  EXPECT_EQ(core::to_string(judge(kc(0.002, 0.0001), zb, no_tol).verdict), "no_datasheet");
  EXPECT_EQ(core::to_string(judge(kc(0.002, 0.0001), zb, no_tol).polarity), "normal");
}

TEST(Verdict, NamesTheMethodWhoseScaleFactorItJudged) {
  Estimate zb;
  zb.value = 1.5;
  for (const ScaleMethod m : {ScaleMethod::histogram_mode, ScaleMethod::least_squares,
                              ScaleMethod::total_least_squares, ScaleMethod::integrated}) {
    ScaleEstimate e = kc(0.0019, 0.00002);
    e.method = m;
    EXPECT_EQ(judge(e, zb, kSheet).method, m);
    EXPECT_EQ(judge(e, zb, GyroDatasheet{}).method, m);  // also when there is nothing to judge
  }
}

// The band is closed: an interval reaching exactly its lower edge is in spec.
TEST(Verdict, AnIntervalEndingOnTheBandsEdgeIsInSpec) {
  Estimate zb;
  zb.value = 1.5;
  ScaleEstimate e = kc(0.0019, 0.00002);
  e.ci95_lo = 0.002 * (1.0 - 10.0 / 100.0);  // the band's lower edge, computed as judge() does
  EXPECT_EQ(judge(e, zb, kSheet).verdict, core::Verdict::kInSpec);
}

// A datasheet may give a negative nominal scale (an axis the lab mounts reversed): the
// polarity compares the signs, so a negative Kc is then normal and a positive one inverted.
TEST(Verdict, PolarityAgainstANegativeNominal) {
  Estimate zb;
  zb.value = 1.5;
  GyroDatasheet reversed = kSheet;
  reversed.nominal_scale_V_per_dps = -0.002;
  EXPECT_EQ(judge(kc(-0.0019, 0.00002), zb, reversed).polarity, core::Polarity::kNormal);
  EXPECT_EQ(judge(kc(0.0019, 0.00002), zb, reversed).polarity, core::Polarity::kInverted);
  EXPECT_EQ(judge(kc(-0.0019, 0.00002), zb, reversed).verdict, core::Verdict::kInSpec);
}

// Across zero with both ends' magnitudes inside the band (-1.9 .. 2.1 mV/(deg/s)): |Kc| may
// still be anything from 0 up, so the verdict is inconclusive, not in spec.
TEST(Verdict, AcrossZeroWithBothEndsInTheBandIsInconclusive) {
  Estimate zb;
  zb.value = 1.5;
  EXPECT_EQ(judge(kc(0.0001, 0.002), zb, kSheet).verdict, core::Verdict::kInconclusive);
}

}  // namespace
}  // namespace gyrorig::calib
