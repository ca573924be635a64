// The campaign's combination (campaign/src/combine.cpp): the weighted mean and the larger of
// its two standard errors, the pooled repeatability, and the figures per gyro axis from the
// trials whose mounting puts its axis along the table's.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "calib_rate_recording.hpp"
#include "gyrorig/calib/rate_figures.hpp"
#include "gyrorig/campaign/combine.hpp"
#include "gyrorig/core/random.hpp"

namespace gyrorig::campaign {
namespace {

TEST(Combine, WeightedMeanWithTheLargerOfTheFitsAndTheSpreadsError) {
  // Two estimates that agree: the fits' error 1/sqrt(1/1 + 1/4) rules.
  const Combined agree = combine({10.0, 10.0}, {1.0, 2.0});
  EXPECT_DOUBLE_EQ(agree.value, 10.0);
  EXPECT_DOUBLE_EQ(agree.std_error_fit, 1.0 / std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(agree.std_error_spread, 0.0);
  EXPECT_DOUBLE_EQ(agree.expanded(), 2.0 / std::sqrt(1.25));
  // Estimates that scatter far beyond their fits: the spread rules.
  const Combined scatter = combine({0.0, 10.0}, {0.1, 0.1});
  EXPECT_DOUBLE_EQ(scatter.value, 5.0);
  // sum w (v - m)^2 = 100 * 25 * 2; / ((n - 1) sum w) = 5000 / 200.
  EXPECT_DOUBLE_EQ(scatter.std_error_spread, 5.0);
  EXPECT_DOUBLE_EQ(scatter.std_error(), 5.0);
  // Weights pull the mean toward the sharper estimate.
  EXPECT_DOUBLE_EQ(combine({0.0, 3.0}, {1.0, 2.0}).value, 0.6);
  // Without standard errors: the plain mean and its standard error s / sqrt(n).
  const Combined plain = combine({1.0, 2.0, 3.0}, {});
  EXPECT_DOUBLE_EQ(plain.value, 2.0);
  EXPECT_DOUBLE_EQ(plain.std_error_spread, 1.0 / std::sqrt(3.0));
  EXPECT_THROW(combine({}, {}), std::invalid_argument);
  EXPECT_THROW(combine({1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(combine({1.0, 2.0}, {1.0}), std::invalid_argument);
}

// The coverage factor: 2 where the fits' error rules or there is one estimate; where the
// spread rules, Student's t at 95.45 % with n - 1 dof: JCGM 100 table G.2 gives 4.53 for 2,
// 2.65 for 5 and 2.37 for 8 (to its three figures).
TEST(Combine, TheSpreadsFewDegreesOfFreedomWidenTheInterval) {
  EXPECT_DOUBLE_EQ(combine({10.0, 10.0}, {1.0, 2.0}).coverage_factor(), 2.0);
  EXPECT_DOUBLE_EQ(combine({10.0}, {1.0}).coverage_factor(), 2.0);
  const Combined three = combine({0.0, 1.0, 3.0}, {0.01, 0.01, 0.01});
  EXPECT_NEAR(three.coverage_factor(), 4.53, 0.005);
  EXPECT_DOUBLE_EQ(three.expanded(), three.coverage_factor() * three.std_error_spread);
  const Combined six = combine({0.0, 1.0, 3.0, 2.0, 5.0, 1.0}, {});
  EXPECT_NEAR(six.coverage_factor(), 2.65, 0.005);
  const Combined nine = combine({0, 1, 3, 2, 5, 1, 4, 2, 2}, std::vector<double>(9, 0.1));
  EXPECT_NEAR(nine.coverage_factor(), 2.37, 0.005);
}

TEST(Combine, SpreadIsTheSampleStandardDeviation) {
  const Spread s = spread({1.0, 2.0, 4.0});
  EXPECT_EQ(s.dof, 2u);
  // Mean 7/3; squared deviations 16/9 + 1/9 + 25/9 = 42/9 over 2 degrees of freedom.
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(7.0 / 3.0));
  EXPECT_EQ(spread({3.0}).dof, 0u);
}

// Two sessions, up and down the Y axis, two repeats each, and one cross-axis session: the
// figures come from the own sessions with the mounting's sign taken out.
TEST(Combine, GyroFiguresTakeTheOwnSessionsAndTheMountingsSign) {
  CampaignSpec spec;
  for (auto [name, m] :
       {std::pair{"up", sim::TableAxis::kY}, std::pair{"down", sim::TableAxis::kMinusY},
        std::pair{"z", sim::TableAxis::kZ}}) {
    Session s;
    s.name = name;
    s.mounting = m;
    spec.sessions.push_back(s);
  }
  std::vector<TrialOutcome> trials;
  const double k[] = {1.0, 1.2, -1.1, -0.9, 0.01, 0.01};
  for (std::size_t i = 0; i < 6; ++i) {
    TrialOutcome t;
    t.id = {i, i / 2, i % 2, 0};
    TableGyroFit g;
    g.channel = "b_gyro_y";
    g.axis = 1;
    g.fit.scale_V_per_dps = {k[i], 0.01, 0, 0, "", 4};
    g.fit.bias_V = {1.5, 0.001, 0, 0, "", 4};
    g.fit.max_residual_ppm_fs = 100.0 * static_cast<double>(i);
    g.truth_line_scale_V_per_dps = i < 2 ? 1.0 : (i < 4 ? -1.0 : 0.01);
    t.table.push_back(g);
    trials.push_back(t);
  }
  const CampaignFigures f = combine_campaign(spec, trials);
  ASSERT_EQ(f.table.size(), 1u);
  const GyroFigures& g = f.table[0];
  EXPECT_EQ(g.own_sessions, (std::vector<std::size_t>{0, 1}));
  EXPECT_DOUBLE_EQ(g.combined.scale_V_per_dps.value, 1.05);  // 1, 1.2, 1.1, 0.9
  EXPECT_DOUBLE_EQ(g.combined.truth_scale_V_per_dps, 1.0);
  EXPECT_DOUBLE_EQ(g.combined.max_residual_ppm_fs.value, 150.0);
  // Pooled over the sessions: each pair's half difference, sqrt((0.02 + 0.02) / 2).
  EXPECT_NEAR(g.combined.repeat_V_per_dps.std, std::sqrt(0.02), 1e-12);
  EXPECT_EQ(g.combined.repeat_V_per_dps.dof, 2u);
  EXPECT_NEAR(g.combined.repeatability_ppm(), 1e6 * std::sqrt(0.02) / 1.05, 1e-6);
  ASSERT_EQ(g.cross_axis.size(), 1u);
  EXPECT_EQ(g.cross_axis[0].session, 2u);
  EXPECT_DOUBLE_EQ(g.cross_axis[0].slope_V_per_dps.value, 0.01);
}

// One session up the Y axis, the campaign the single-session tests combine.
CampaignSpec one_session_up() {
  CampaignSpec spec;
  Session up;
  up.name = "up";
  up.mounting = sim::TableAxis::kY;
  spec.sessions.push_back(up);
  return spec;
}

// The Y gyro's line in trial i of session 0: scale k and bias 1.5 with these errors.
TrialOutcome y_trial(std::size_t i, double k, double k_se, double bias_se) {
  TrialOutcome t;
  t.id = {i, 0, i, 0};
  TableGyroFit g;
  g.channel = "b_gyro_y";
  g.axis = 1;
  g.fit.scale_V_per_dps = {k, k_se, 0, 0, "", 4};
  g.fit.bias_V = {1.5, bias_se, 0, 0, "", 4};
  t.table.push_back(g);
  return t;
}

// Trials of one session share their design: each is weighted by the session's pooled fit
// error, not by its own estimate of few degrees of freedom (one that came out small took the
// mean and the interval with it).
TEST(Combine, TrialsOfOneSessionAreWeightedByItsPooledFitError) {
  const CampaignSpec spec = one_session_up();
  std::vector<TrialOutcome> trials;
  const double k[] = {1.0, 2.0}, se[] = {0.001, 0.1};
  for (std::size_t i = 0; i < 2; ++i) trials.push_back(y_trial(i, k[i], se[i], se[i]));
  const TableFigures& f = combine_campaign(spec, trials).table.at(0).combined;
  EXPECT_DOUBLE_EQ(f.scale_V_per_dps.value, 1.5);
  const double pooled = std::sqrt((4 * 0.001 * 0.001 + 4 * 0.1 * 0.1) / 8);
  EXPECT_DOUBLE_EQ(f.scale_V_per_dps.std_error_fit, pooled / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(f.bias_V.std_error_fit, pooled / std::sqrt(2.0));
}

// A trial whose rest gave no noise figure (rest_noise refused it) is left out of the noise,
// and the gyro keeps the others' (once all were dropped with it: one rest in 600).
TEST(Combine, ARestWithoutANoiseFigureLeavesTheOthers) {
  const CampaignSpec spec = one_session_up();
  std::vector<TrialOutcome> trials;
  const double arw[] = {0.9, 0.0, 1.1}, logged[] = {0.95, 7.0, 0.97};
  for (std::size_t i = 0; i < 3; ++i) {
    TrialOutcome t = y_trial(i, 1.0, 0.01, 0.001);
    TableGyroFit& g = t.table.at(0);
    OwnAxisFigures o;
    o.zero_rate_scale_V_per_dps = {1.0, 0.01, 0, 0, "", 4};
    o.nonlinearity_ppm_fs = {100.0, 10.0, 0, 0, "", 4};
    o.asymmetry_ppm = {0.0, 10.0, 0, 0, "", 4};
    if (i != 1) {
      o.angle_random_walk_deg_per_rth = calib::Estimate{arw[i], 0.05, 0, 0, "", 900};
      o.bias_instability_dps = calib::Estimate{0.04, 0.004, 0, 0, "", 50};
    }
    g.figures = o;
    pipeline::RateFiguresTruth truth;
    truth.angle_random_walk_deg_per_rth = 0.6;
    truth.angle_random_walk_as_logged_deg_per_rth = logged[i];
    truth.bias_instability_dps = 0.03;
    g.truth_figures = truth;
    trials.push_back(t);
  }
  const TableFigures& f = combine_campaign(spec, trials).table.at(0).combined;
  EXPECT_EQ(f.angle_random_walk_deg_per_rth.count, 2u);
  EXPECT_DOUBLE_EQ(f.angle_random_walk_deg_per_rth.value, 1.0);  // equal weights
  EXPECT_DOUBLE_EQ(f.truth_angle_random_walk_as_logged_deg_per_rth, 0.96);
  EXPECT_EQ(f.bias_instability_dps.count, 2u);
  EXPECT_EQ(f.zero_rate_scale_V_per_dps.count, 3u);  // the other figures keep every trial
}

// Trial i of one session: step means of f at the profile's rates with white scatter sigma_V
// from `rng`, its cubic and figures as own_axis_figures gives them, and as its truth the
// same of f without noise.
TrialOutcome cubic_trial(std::size_t i, const std::function<double(double)>& f, double sigma_V,
                         core::RandomStream& rng) {
  std::vector<calib::RateStepMean> exact;
  for (double x : calib::test::kRates) exact.push_back({x, f(x)});
  std::vector<calib::RateStepMean> steps = exact;
  for (auto& m : steps) m.mean_V += sigma_V * rng.normal();
  TrialOutcome t = y_trial(i, 1.9e-3, 1e-6, 1e-4);
  TableGyroFit& g = t.table.at(0);
  OwnAxisFigures o;
  o.polynomial = calib::fit_rate_polynomial(steps, 3, sigma_V);
  o.zero_rate_scale_V_per_dps = o.polynomial.zero_rate_scale_V_per_dps;
  o.nonlinearity_ppm_fs = calib::nonlinearity(o.polynomial).ppm_fs;
  o.asymmetry_ppm = calib::scale_asymmetry(steps, sigma_V).ppm;
  g.figures = o;
  pipeline::RateFiguresTruth tf;
  tf.polynomial = calib::fit_rate_polynomial(exact, 3, 0.0);
  tf.nonlinearity_ppm_fs = calib::nonlinearity(tf.polynomial).ppm_fs.value;
  g.truth_figures = tf;
  return t;
}

// One session's trials of a pure odd bend kx + cx^3 (no even part: the deviations at +-300
// tie) with white scatter sigma_V on each step mean.
std::vector<TrialOutcome> bend_trials(std::size_t n, double sigma_V, std::uint64_t seed) {
  const double k = 1.9e-3, c = 1.9e-3 * 5e-8;
  core::RandomStream rng(seed, "campaign_combine_test", "bend");
  std::vector<TrialOutcome> trials;
  for (std::size_t i = 0; i < n; ++i) {
    trials.push_back(cubic_trial(
        i, [&](double x) { return 1.49 + k * x + c * x * x * x; }, sigma_V, rng));
  }
  return trials;
}

// The campaign's nonlinearity is the one of the trials' mean cubic: here, one session, so
// equal weights, the coefficients' plain mean and its covariance sum Cov / n^2, computed
// independently.
TEST(Combine, TheNonlinearityIsTakenOnTheTrialsMeanCubic) {
  const std::vector<TrialOutcome> trials = bend_trials(3, 5e-5, 1);
  calib::RatePolynomial mean = trials[0].table[0].figures->polynomial;
  mean.coefficients.setZero();
  mean.covariance.setZero();
  for (const auto& t : trials) {
    mean.coefficients += t.table[0].figures->polynomial.coefficients / 3.0;
    mean.covariance += t.table[0].figures->polynomial.covariance / 9.0;
  }
  const calib::Estimate expected = calib::nonlinearity(mean).ppm_fs;
  const Combined& got =
      combine_campaign(one_session_up(), trials).table.at(0).combined.nonlinearity_ppm_fs;
  EXPECT_NEAR(got.value, expected.value, 1e-9 * expected.value);
  EXPECT_NEAR(got.std_error_fit, expected.std_error, 1e-9 * expected.std_error);
  EXPECT_EQ(got.count, 3u);
}

// Its truth is the mean noiseless cubic's: two trials whose even terms are opposite (as the
// centripetal force on the g-sensitivity is between mountings) average to the odd bend alone,
// whose nonlinearity is the closed form of RateFigures.TheNonlinearityOfAPureCubicIsItsClosedForm,
// below either trial's own.
TEST(Combine, TheNonlinearitysTruthIsTheMeanNoiselessCubics) {
  const double k = 1.9e-3, c = 1.9e-3 * 5e-8, q = 1.9e-3 * 1e-6;
  core::RandomStream rng(1, "campaign_combine_test", "even");
  std::vector<TrialOutcome> trials;
  for (std::size_t i = 0; i < 2; ++i) {
    const double e = i == 0 ? q : -q;
    trials.push_back(cubic_trial(
        i, [&](double x) { return 1.49 + k * x + e * x * x + c * x * x * x; }, 1e-5, rng));
  }
  double s2 = 0.0, s4 = 0.0;
  for (double x : calib::test::kRates) {
    s2 += x * x;
    s4 += x * x * x * x;
  }
  const double odd = c * 300.0 * (300.0 * 300.0 - s4 / s2) / ((k + c * s4 / s2) * 300.0) * 1e6;
  const TableFigures& f = combine_campaign(one_session_up(), trials).table.at(0).combined;
  EXPECT_NEAR(f.truth_nonlinearity_ppm_fs, odd, 1e-6);
  EXPECT_GT(trials[0].table[0].truth_figures->nonlinearity_ppm_fs, odd + 100.0);
}

// Why: at a tie the largest |deviation| is |odd| + |even|, and the even part's noise only
// raises it (by sqrt(2 / pi) of its standard error, truly zero here). Over 400 campaigns of
// 6 trials, the mean of the trials' figures keeps each trial's bias whole while its standard
// error falls by sqrt(6) (its interval covered 0.65); the mean cubic's figure folds noise
// sqrt(6) smaller, so its bias is about 1 / sqrt(6) = 0.41 of the other's (asserted under
// 0.6: the two biases' Monte Carlo errors are under 5 % of the larger), and its interval
// covers at 95.45 % within 3 binomial errors (0.011 each at 400) below, and up to 0.995 above:
// a folded figure's interval is conservative at a tie
// (RateFigures.TheNonlinearitysStandardErrorAtATieIsConservative, 1.07).
TEST(Combine, TheMeanCubicsNonlinearityCarriesLessOfTheFoldsBias) {
  const int campaigns = 400;
  double bias_mean_cubic = 0.0, bias_mean_figure = 0.0;
  int covered = 0, covered_figures = 0;
  for (int s = 1; s <= campaigns; ++s) {
    const std::vector<TrialOutcome> trials = bend_trials(6, 5e-5, std::uint64_t(s));
    const double truth = trials[0].table[0].truth_figures->nonlinearity_ppm_fs;
    const Combined& c =
        combine_campaign(one_session_up(), trials).table.at(0).combined.nonlinearity_ppm_fs;
    // The trials' figures combined as the other figures are (one session: its pooled error).
    std::vector<double> values;
    double pooled = 0.0;
    for (const auto& t : trials) {
      values.push_back(t.table[0].figures->nonlinearity_ppm_fs.value);
      pooled += std::pow(t.table[0].figures->nonlinearity_ppm_fs.std_error, 2) / 6.0;
    }
    const Combined figures = combine(values, std::vector<double>(6, std::sqrt(pooled)));
    bias_mean_cubic += (c.value - truth) / campaigns;
    bias_mean_figure += (figures.value - truth) / campaigns;
    covered += std::abs(c.value - truth) <= c.expanded();
    covered_figures += std::abs(figures.value - truth) <= figures.expanded();
  }
  RecordProperty("bias_mean_cubic_ppm_fs", std::to_string(bias_mean_cubic));
  RecordProperty("bias_mean_figure_ppm_fs", std::to_string(bias_mean_figure));
  RecordProperty("coverage", std::to_string(double(covered) / campaigns));
  RecordProperty("coverage_of_the_figures_mean",
                 std::to_string(double(covered_figures) / campaigns));
  EXPECT_GT(bias_mean_figure, 0.0);
  EXPECT_LT(std::abs(bias_mean_cubic), 0.6 * bias_mean_figure);
  EXPECT_GE(double(covered) / campaigns, 0.917);
  EXPECT_LE(double(covered) / campaigns, 0.995);
  EXPECT_LT(double(covered_figures) / campaigns, 0.8);
}

}  // namespace
}  // namespace gyrorig::campaign
