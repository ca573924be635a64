// Every reference's Kc at once: the GLS mean against its closed forms (a shared part that never
// averages down; independent references' inverse-variance mean), against a simulation of
// correlated estimates drawn from the covariance it assumes, the normalized error's flag, the
// split of a real budget, and bad input.
#include "gyrorig/calib/reference_combination.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

ReferenceScale ref(const char* name, double kc, double shared, double own, double dof = 1e9) {
  return {name, kc, shared, own, dof};
}

TEST(CombineReferences, ASharedPartNeverAveragesDown) {
  // Equal shared parts s: the weights are the own parts' inverse variances, and the variance
  // is s^2 plus the own parts' inverse-variance mean's (the shared draw is in every Kc).
  const double s = 2e-6, o1 = 4e-6, o2 = 1e-6;
  const CombinedScale c =
      combine_references({ref("potentiometer", 2.0e-3, s, o1), ref("encoder", 2.001e-3, s, o2)});
  const double w1 = (1 / (o1 * o1)) / (1 / (o1 * o1) + 1 / (o2 * o2));
  EXPECT_NEAR(c.weights[0], w1, 1e-12);
  EXPECT_NEAR(c.weights[1], 1.0 - w1, 1e-12);
  EXPECT_NEAR(c.kc_V_per_dps.value, w1 * 2.0e-3 + (1 - w1) * 2.001e-3, 1e-15);
  const double u = std::sqrt(s * s + 1.0 / (1 / (o1 * o1) + 1 / (o2 * o2)));
  EXPECT_NEAR(c.kc_V_per_dps.std_error, u, 1e-9 * u);
  EXPECT_GT(c.kc_V_per_dps.std_error, s);
  // The difference's shared parts cancel: d = 1e-6 against sqrt(o1^2 + o2^2).
  ASSERT_EQ(c.agreement.size(), 1u);
  EXPECT_NEAR(c.agreement[0].u_difference_V_per_dps, std::sqrt(o1 * o1 + o2 * o2), 1e-18);
  EXPECT_NEAR(c.agreement[0].normalized_error, -1e-6 / (2 * std::sqrt(o1 * o1 + o2 * o2)), 1e-12);
  EXPECT_FALSE(c.agreement[0].disagree);
  EXPECT_TRUE(c.consistent);
}

TEST(CombineReferences, ALargerSharedPartIsCountedAsItsOwnNeverSubtracted) {
  // The pot's shared part larger than the encoder's whole: with s_i s_j as the covariance the
  // fit would weigh the pot negatively (subtract the pot's wander from the encoder); with
  // min(s_i, s_j)^2 the pot's excess is its own, its weight is small and positive, and the
  // result is the closed form of two references with shared m = 1 and own parts
  // o_pot^2 + (s_pot^2 - m^2) and o_enc^2.
  const CombinedScale c =
      combine_references({ref("potentiometer", 1.0, 3.0, 4.0), ref("encoder", 1.0, 1.0, 0.5)});
  const double v1 = 16.0 + 9.0 - 1.0, v2 = 0.25;
  EXPECT_NEAR(c.weights[0], (1 / v1) / (1 / v1 + 1 / v2), 1e-12);
  EXPECT_GT(c.weights[0], 0.0);
  EXPECT_NEAR(c.kc_V_per_dps.std_error, std::sqrt(1.0 + 1.0 / (1 / v1 + 1 / v2)), 1e-12);
  EXPECT_NEAR(c.agreement[0].u_difference_V_per_dps, std::sqrt(9.0 + 1.0 - 2.0 + 16.0 + 0.25),
              1e-12);
}

TEST(CombineReferences, IndependentReferencesGiveTheInverseVarianceMean) {
  const double kc[3] = {1.0, 1.02, 0.99}, o[3] = {0.01, 0.02, 0.04};
  const CombinedScale c = combine_references(
      {ref("a", kc[0], 0, o[0], 40), ref("b", kc[1], 0, o[1], 12), ref("c", kc[2], 0, o[2], 80)});
  double sw = 0, swk = 0;
  for (int i = 0; i < 3; ++i) {
    sw += 1 / (o[i] * o[i]);
    swk += kc[i] / (o[i] * o[i]);
  }
  const double mean = swk / sw;
  EXPECT_NEAR(c.kc_V_per_dps.value, mean, 1e-14);
  EXPECT_NEAR(c.kc_V_per_dps.std_error, std::sqrt(1 / sw), 1e-14);
  EXPECT_DOUBLE_EQ(c.kc_V_per_dps.dof, 12.0);  // the smallest
  double chi2 = 0;
  for (int i = 0; i < 3; ++i) chi2 += std::pow((kc[i] - mean) / o[i], 2);
  EXPECT_NEAR(c.chi_square, chi2, 1e-10);
  EXPECT_EQ(c.chi_square_dof, 2);
  EXPECT_NEAR(c.p_value, std::exp(-chi2 / 2), 1e-12);  // chi-square with 2 dof: e^(-x/2)
  EXPECT_EQ(c.agreement.size(), 3u);
}

TEST(CombineReferences, ReferencesBeyondTheirUncertaintiesAreFlagged) {
  // A pot whose protractor slope is off by three of the difference's standard uncertainties.
  const double o1 = 3e-6, o2 = 4e-6, ud = 5e-6;
  const CombinedScale c = combine_references(
      {ref("potentiometer", 2.0e-3 + 3 * ud, 1e-6, o1), ref("encoder", 2.0e-3, 1e-6, o2)});
  EXPECT_NEAR(c.agreement[0].normalized_error, 1.5, 1e-9);
  EXPECT_TRUE(c.agreement[0].disagree);
  EXPECT_FALSE(c.consistent);
  EXPECT_LT(c.p_value, 0.01);  // chi2 = 9 with one dof
}

TEST(CombineReferences, ASimulationOfItsCovarianceGivesItsSpreadAndFlagRate) {
  // Kc_i = K + m z0 + sqrt(s_i^2 - m^2) y_i + o_i z_i with m = min s, the model's draw, 20000
  // times: the mean's spread is the stated u to the 1 % a sample of 20000 allows (sd of a
  // variance ratio sqrt(2 / 20000)), and |E_n| > 1 in P(|Z| > 2) = 4.55 % of draws (binomial
  // sd 0.15 %).
  const double s[2] = {3e-6, 2.5e-6}, o[2] = {5e-6, 1.5e-6}, K = 1.9e-3;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> z;
  const int n = 20000;
  double sum = 0, sum2 = 0, u = 0;
  int flagged = 0;
  for (int k = 0; k < n; ++k) {
    const double z0 = z(rng), m = std::min(s[0], s[1]);
    double kc[2];
    for (int i = 0; i < 2; ++i)
      kc[i] = K + m * z0 + std::sqrt(s[i] * s[i] - m * m) * z(rng) + o[i] * z(rng);
    const CombinedScale c =
        combine_references({ref("a", kc[0], s[0], o[0]), ref("b", kc[1], s[1], o[1])});
    sum += c.kc_V_per_dps.value - K;
    sum2 += std::pow(c.kc_V_per_dps.value - K, 2);
    u = c.kc_V_per_dps.std_error;
    flagged += c.consistent ? 0 : 1;
  }
  const double var = sum2 / n - std::pow(sum / n, 2);
  EXPECT_NEAR(var / (u * u), 1.0, 4 * std::sqrt(2.0 / n));
  EXPECT_NEAR(flagged / double(n), 0.0455, 4 * 0.0015);
}

TEST(ReferenceScale, EveryLineIsOwnOrShared) {
  UncertaintyBudget b;
  b.kc_V_per_dps = -2e-3;
  b.dof_effective = 55;
  auto add = [&b](const char* source, double c) {
    BudgetLine l;
    l.source = source;
    l.contribution_V_per_dps = c;
    b.lines.push_back(l);
  };
  add("gyro_noise", 3e-6);
  add("reference_noise", 1e-6);
  add("reference_scale", 2e-6);
  add("bend", 4e-6);
  add("eccentricity", 2e-6);
  const ReferenceScale r = reference_scale("potentiometer", b);
  EXPECT_EQ(r.kc_V_per_dps, -2e-3);
  EXPECT_EQ(r.dof, 55);
  EXPECT_NEAR(r.u_shared_V_per_dps, 5e-6, 1e-18);
  EXPECT_NEAR(r.u_own_V_per_dps, 3e-6, 1e-18);
  add("something_new", 1e-6);
  EXPECT_THROW(reference_scale("potentiometer", b), std::logic_error);
}

TEST(ReferenceScale, SplitsEveryLineARealBudgetHas) {
  // A budget with every optional line present: bend applied, an encoder with a stated
  // eccentricity, a clock fit. None is left unclassified.
  BudgetInput in;
  in.kc_V_per_dps = 2e-3;
  in.s_omega_dps2 = 4e7;
  in.s_alpha_dps2_per_s2 = 9e8;
  in.swing_frequency_Hz = 0.75;
  in.sample_rate_Hz = 200;
  in.gyro_rest_variance_V2 = 1e-6;
  in.gyro_rest_dof = 900;
  in.angle_rest_variance_deg2 = 4e-4;
  in.angle_rest_dof = 900;
  in.swing_bootstrap_rel_variance = 1e-8;
  in.swing_bootstrap_dof = 30;
  in.reference_is_encoder = true;
  in.eccentricity_arcsec = 20.0;
  in.bend_applied = true;
  in.bend.rel_std = 1e-4;
  in.clock_tolerance_ppm = 50;
  in.clock_fit_rel_std = 1e-5;
  in.clock_fit_dof = 100;
  const UncertaintyBudget b = uncertainty_budget(in);
  const ReferenceScale r = reference_scale("encoder", b);
  double all2 = 0;
  for (const auto& l : b.lines) all2 += l.contribution_V_per_dps * l.contribution_V_per_dps;
  EXPECT_NEAR(std::hypot(r.u_shared_V_per_dps, r.u_own_V_per_dps), std::sqrt(all2),
              1e-12 * std::sqrt(all2));
  EXPECT_NEAR(std::hypot(r.u_shared_V_per_dps, r.u_own_V_per_dps), b.combined_V_per_dps,
              1e-9 * b.combined_V_per_dps);
}

TEST(CombineReferences, RefusesWhatNoBudgetGivesAndSaysWhyARecordingIsNotCombined) {
  EXPECT_THROW(combine_references({ref("a", 1, 0, 1)}), core::InputError);
  EXPECT_THROW(combine_references({ref("a", 1, -1, 1), ref("b", 1, 0, 1)}), core::InputError);
  EXPECT_THROW(combine_references({ref("a", 1, 0, 1, 0), ref("b", 1, 0, 1)}), core::InputError);
  const auto reason = [](const CombinedScale& c) {
    EXPECT_TRUE(c.weights.empty());
    EXPECT_EQ(c.references.size(), 2u);
    return c.absent_reason;
  };
  EXPECT_NE(reason(combine_references({ref("a", NAN, 0, 1), ref("b", 1, 0, 1)}))
                .find("the a's Kc or its uncertainty is not a finite number"),
            std::string::npos);
  EXPECT_NE(reason(combine_references({ref("a", 1, 0, INFINITY), ref("b", 1, 0, 1)}))
                .find("not a finite number"),
            std::string::npos);
  // An encoder wired to count the other way: its Kc has the other sign, reported, not combined.
  EXPECT_NE(reason(combine_references({ref("potentiometer", 1, 0, 1), ref("encoder", -1, 0, 1)}))
                .find("the encoder's Kc has the other sign from the potentiometer's"),
            std::string::npos);
  EXPECT_NE(reason(combine_references({ref("a", 1, 1, 0), ref("b", 1, 1, 1)}))
                .find("the a's budget has no part of its own"),
            std::string::npos);
}

}  // namespace
}  // namespace gyrorig::calib
