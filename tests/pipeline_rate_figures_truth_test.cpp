// The as-built truth of the rate table's figures (pipeline/src/rate_figures_truth.cpp)
// against hand computations from the gyro's spec.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"
#include "gyrorig/pipeline/rate_figures_truth.hpp"
#include "gyrorig/pipeline/rate_table.hpp"
#include "gyrorig/sensors/data_logger.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sim/rate_table.hpp"

namespace gyrorig::pipeline {
namespace {

const std::vector<double> kRates{10, -10, 20, -20, 50, -50, 100, -100, 200, -200, 300, -300};

std::vector<calib::RateStepWindow> windows() {
  std::vector<calib::RateStepWindow> w;
  for (double x : kRates) w.push_back({x, 0.0, 1.0});
  return w;
}

// The IDG-300's Y axis as the preset has it, the errors this test needs set by hand.
sensors::GyroAxisSpec y_axis() {
  sensors::GyroAxisSpec a;
  a.output = "y";
  a.sense_axis = 1;
  a.scale_V_per_dps = 2.1e-3;
  a.zero_rate_V = 1.48;
  a.full_scale_dps = 500.0;
  a.nonlinearity_pct_fs = 1.0;
  a.noise_density_dps_per_rtHz = 0.01;
  a.bias_instability_dps = 0.03;
  a.g_sensitivity_dps_per_g = {0.1, 0.2, 0.3};
  return a;
}

// Without misalignment: the cubic k = 1 % / 0.4 / 500^2 of sensors' definition; on the
// symmetric steps the line of x + k x^3 has slope 1 + k S4 / S2 and the deviation of the
// cubic from it is largest at 300: k 300 (300^2 - S4 / S2), over the full-scale output
// (1 + k S4 / S2) 300. By hand, S2 = 2 * 143000, S4 = 2 * 9806420000.
TEST(RateFiguresTruth, AnAlignedAxisByHand) {
  const RateFiguresTruth t = rate_figures_truth(y_axis(), {0.0, 0.0, 0.0}, windows());
  const double k = 0.01 / 0.4 / (500.0 * 500.0), ratio = 9806420000.0 / 143000.0;
  EXPECT_DOUBLE_EQ(t.zero_rate_scale_V_per_dps, 2.1e-3);
  EXPECT_NEAR(t.line_scale_V_per_dps, 2.1e-3 * (1.0 + k * ratio), 1e-15);
  EXPECT_NEAR(t.nonlinearity_ppm_fs, k * (90000.0 - ratio) / (1.0 + k * ratio) * 1e6, 1e-6);
  EXPECT_NEAR(t.asymmetry_ppm, 0.0, 1e-6);
  EXPECT_EQ(t.T_row, Eigen::Vector3d(0.0, 1.0, 0.0));
  EXPECT_NEAR(t.g_sensitivity_dps_per_g[0], 0.1, 1e-15);
  EXPECT_NEAR(t.g_sensitivity_dps_per_g[2], 0.3, 1e-15);
  EXPECT_DOUBLE_EQ(t.angle_random_walk_deg_per_rth, 0.6);  // 0.01 deg/sqrt(s) * 60
  EXPECT_DOUBLE_EQ(t.bias_instability_dps, 0.03);
}

// Turned 1 deg about z: the Y axis senses R e_y = (-sin 1, cos 1, 0), so T's row is
// (-tan 1, 1, 0) and the scale along y is K cos 1; 1 % cross-axis toward z adds
// (0, 0, 0.01) before the turn. The g-sensitivity turns with the chip:
// (0.1 c - 0.2 s, 0.1 s + 0.2 c, 0.3) over the own component cos 1.
TEST(RateFiguresTruth, AMisalignedAxisByHand) {
  sensors::GyroAxisSpec a = y_axis();
  a.cross_axis_pct = {0.0, 0.0, 1.0};
  a.scale_asymmetry_ppm = 500.0;
  const RateFiguresTruth t = rate_figures_truth(a, {0.0, 0.0, 1.0}, windows());
  const double c = std::cos(1.0 / core::kDegPerRad), s = std::sin(1.0 / core::kDegPerRad);
  EXPECT_NEAR(t.zero_rate_scale_V_per_dps, 2.1e-3 * c, 1e-18);
  EXPECT_NEAR(t.T_row(0), -s / c, 1e-15);
  EXPECT_EQ(t.T_row(1), 1.0);
  EXPECT_NEAR(t.T_row(2), 0.01 / c, 1e-15);
  EXPECT_NEAR(t.g_sensitivity_dps_per_g[0], (0.1 * c - 0.2 * s) / c, 1e-15);
  EXPECT_NEAR(t.g_sensitivity_dps_per_g[1], (0.1 * s + 0.2 * c) / c, 1e-15);
  EXPECT_NEAR(t.g_sensitivity_dps_per_g[2], 0.3 / c, 1e-15);
  // Each side's line is (1 +- a / 2) times the odd transfer's: (K+ - K-) / K = a exactly.
  EXPECT_NEAR(t.asymmetry_ppm, 500.0, 1e-6);
}

// The slope of the least-squares line of f over the rates of one sign, by hand.
double side_slope(double sign, double (*f)(double)) {
  double n = 0.0, sx = 0.0, sy = 0.0;
  for (double x : kRates) {
    if (x * sign <= 0.0) continue;
    n += 1.0;
    sx += x;
    sy += f(x);
  }
  double sxx = 0.0, sxy = 0.0;
  for (double x : kRates) {
    if (x * sign <= 0.0) continue;
    sxx += (x - sx / n) * (x - sx / n);
    sxy += (x - sx / n) * (f(x) - sy / n);
  }
  return sxy / sxx;
}

// On the table, 5 cm out along the board's x with 0.1 (deg/s)/g along it: the centripetal
// specific force -omega^2 r adds c x^2 deg/s, c = -0.1 r / g / (180 / pi)^2, even in the rate.
// Each side's line takes c times its slope Q of x^2, of opposite signs, beside the odd
// transfer's common slope S: A = 2 (K+ - K-) / (K+ + K-) = 2 c Q+ / S+, here -93 ppm.
TEST(RateFiguresTruth, TheCentripetalTermOnTheTableByHand) {
  sensors::GyroAxisSpec a = y_axis();
  a.g_sensitivity_dps_per_g = {0.1, 0.0, 0.0};
  const RateFiguresTruth t =
      rate_figures_truth(a, {0.0, 0.0, 0.0}, windows(), {3, std::nan(""), {0.05, 0.0, 0.0}});
  const double c = -0.1 * 0.05 / 9.80665 / (core::kDegPerRad * core::kDegPerRad);
  const double q = side_slope(1.0, [](double x) { return x * x; });
  const double odd =
      side_slope(1.0, [](double x) { return x + 0.01 / 0.4 / 250000.0 * x * x * x; });
  const double hand = 2.0 * c * q / odd * 1e6;
  RecordProperty("asymmetry_ppm", std::to_string(t.asymmetry_ppm));
  EXPECT_NEAR(t.asymmetry_ppm, hand, 1e-6 * std::abs(hand));
  // The line over +- rates does not see an even term: the line scale is unchanged.
  EXPECT_DOUBLE_EQ(t.line_scale_V_per_dps,
                   rate_figures_truth(y_axis(), {0.0, 0.0, 0.0}, windows()).line_scale_V_per_dps);
}

// The scale at the run's temperature, given, is the zero-rate scale and scales the line's;
// the ratios (nonlinearity, asymmetry) do not change.
TEST(RateFiguresTruth, TheOwnAxisScaleAtTheRunsTemperature) {
  const RateFiguresTruth ref = rate_figures_truth(y_axis(), {0.0, 0.0, 0.0}, windows());
  const RateFiguresTruth warm = rate_figures_truth(y_axis(), {0.0, 0.0, 0.0}, windows(),
                                                   {3, 2.1e-3 * 0.9997, Eigen::Vector3d::Zero()});
  EXPECT_DOUBLE_EQ(warm.zero_rate_scale_V_per_dps, 2.1e-3 * 0.9997);
  EXPECT_NEAR(warm.line_scale_V_per_dps, ref.line_scale_V_per_dps * 0.9997, 1e-18);
  EXPECT_NEAR(warm.nonlinearity_ppm_fs, ref.nonlinearity_ppm_fs, 1e-6);
}

TEST(RateFiguresTruth, RefusesStepsThatCannotGiveTheFigures) {
  std::vector<calib::RateStepWindow> one_side;
  for (double x : {10.0, 20.0, 50.0, 100.0}) one_side.push_back({x, 0.0, 1.0});
  EXPECT_THROW(rate_figures_truth(y_axis(), {0.0, 0.0, 0.0}, one_side), core::InputError);
}

// The logged ARW's closed forms: no filter folds the whole internal band, D times the
// density's square (D = 2000 / 200); no noise leaves the ADC's rounding, lsb / sqrt(12 fs).
TEST(LoggedArw, ClosedFormsWithoutAFilterAndWithoutNoise) {
  sensors::GyroAxisSpec axis = sensors::paper_suite("idg300").board.gyro.axes.at(1);
  sensors::LoggerSpec logger = sensors::paper_logger();
  axis.lpf.order = 0;
  logger.adc_bits = 24;
  const double N = axis.noise_density_dps_per_rtHz, s = axis.scale_V_per_dps;
  const double lsb24 = 3.3 / std::ldexp(1.0, 24) / s;
  EXPECT_NEAR(pipeline::logged_angle_random_walk_deg_per_rth(axis, logger, 2000.0, s),
              60.0 * std::sqrt(10.0 * N * N + lsb24 * lsb24 / 12.0 / 200.0), 1e-12);
  axis.noise_density_dps_per_rtHz = 0.0;
  logger.adc_bits = 12;
  const double lsb = 3.3 / 4096.0 / s;
  EXPECT_NEAR(pipeline::logged_angle_random_walk_deg_per_rth(axis, logger, 2000.0, s),
              60.0 * lsb / std::sqrt(12.0 * 200.0), 1e-12);
}

// An anti-alias filter far below the logger's Nyquist frequency (1 Hz against 100 Hz) leaves
// nothing to fold: the density is the gyro's own but for the filter's response at the
// aliases (|H(200 Hz)|^2 = 6e-10 for a 2-pole Butterworth) and the 24-bit lsb (4e-8 of N^2);
// 1e-6 holds both, and a fold of the whole band would read sqrt(10) = 3.16 times. Its impulse
// response is 12 700 samples long: the slow filter the residue-class sum exists for.
TEST(LoggedArw, ASlowAntiAliasFilterLeavesTheGyrosOwnDensity) {
  const sensors::GyroAxisSpec axis = sensors::paper_suite("idg300").board.gyro.axes.at(1);
  sensors::LoggerSpec logger = sensors::paper_logger();
  logger.adc_bits = 24;
  logger.anti_alias.order = 2;
  logger.anti_alias.corner_Hz = 1.0;
  const double arw =
      pipeline::logged_angle_random_walk_deg_per_rth(axis, logger, 2000.0, axis.scale_V_per_dps);
  EXPECT_NEAR(arw / (60.0 * axis.noise_density_dps_per_rtHz), 1.0, 1e-6);
}

// The logged ARW of a 600 s rest of the IDG-300's white noise through the sensor chain
// itself (its 140 Hz filter at 2000 Hz, the paper's 200 Hz logger at `bits`): the density read
// as the variance of 0.25 s block means (50 samples, far beyond the filter's 1 ms) times their
// length, and the prediction for the same chain.
std::pair<double, double> logged_arw_measured_and_predicted(int bits, std::uint64_t seed) {
  sensors::BoardSpec board = sensors::paper_suite("idg300").board;
  sensors::GyroAxisSpec& axis = board.gyro.axes.at(1);
  axis.bias_instability_dps = 0.0;
  axis.rate_random_walk_dps_per_rts = 0.0;
  sensors::LoggerSpec logger = sensors::paper_logger();
  logger.adc_bits = bits;
  const double rate_Hz = 2000.0, seconds = 600.0;
  sensors::MotionTruth m;
  m.rate_Hz = rate_Hz;
  const auto n = static_cast<Eigen::Index>(seconds * rate_Hz);
  m.t_s = Eigen::VectorXd::LinSpaced(n, 0.0, double(n - 1) / rate_Hz);
  m.theta_rad = Eigen::VectorXd::Zero(n);
  m.w_I_rad_s = Eigen::MatrixX3d::Zero(n, 3);
  m.f_I_m_s2 = Eigen::MatrixX3d::Zero(n, 3);
  m.f_I_m_s2.col(2).setConstant(9.81);
  const sensors::AnalogOutput out = sensors::RateGyro(board, 1, rate_Hz).measure(m, seed);
  const sensors::DataLogger dl(logger, rate_Hz);
  const Eigen::VectorXd v = dl.record(out.V, 0, dl.sample_count(seconds - 1.0));
  const Eigen::Index block = 50, blocks = v.size() / block;
  Eigen::VectorXd means(blocks);
  for (Eigen::Index b = 0; b < blocks; ++b) means(b) = v.segment(b * block, block).mean();
  const double var = (means.array() - means.mean()).square().sum() / double(blocks - 1);
  const double density_dps = std::sqrt(var * double(block) / 200.0) / axis.scale_V_per_dps;
  return {60.0 * density_dps, pipeline::logged_angle_random_walk_deg_per_rth(axis, logger, rate_Hz,
                                                                             axis.scale_V_per_dps)};
}

// 2400 blocks give the density a standard error of 1.4 %; 6 % is four of them. At 16 bits
// the folding alone is tested (seeds 5 ... 9 read 0.4 % over it on average); at 12 bits the
// ADC's lsb^2 / 12 joins it, Sheppard's value, exact when the noise spans several lsb: here
// the samples' sigma is about 0.45 lsb and the same seeds read 2 % under it, inside the 6 %.
// The gyro's own density (0.6 deg/sqrt(h)) is 26 % and 37 % lower: the unfolded reading
// fails both.
TEST(LoggedArw, IsWhatTheSensorChainRecords) {
  for (const int bits : {16, 12}) {
    const auto [measured, predicted] = logged_arw_measured_and_predicted(bits, 5);
    RecordProperty("measured_deg_per_rth_" + std::to_string(bits) + "_bits",
                   std::to_string(measured));
    RecordProperty("predicted_deg_per_rth_" + std::to_string(bits) + "_bits",
                   std::to_string(predicted));
    EXPECT_NEAR(measured / predicted, 1.0, 0.06) << bits << " bits";
    EXPECT_GT(predicted, 1.3 * 0.6) << bits << " bits";
  }
}

// The position method's truth against calib::fit_turns on the noiseless as-built transfer
// sampled over the profile the table commands: the cubic, a large asymmetry and an even
// (centripetal-like) term all in the output, the latter two cancelling between the moves.
// The trapezoid's error at 1 kHz on the smooth ramps is below 1e-9 of the scale, the cubic's
// share k3 r^2 (H + 5R/8)/(H + R) is 1.3e-3 of it: the tolerance, 1e-7 relative, tells them
// apart by four orders.
TEST(PositionScaleTruth, IsWhatTheTurnsFitFindsOnTheNoiselessTransfer) {
  sensors::GyroAxisSpec a = y_axis();
  a.scale_asymmetry_ppm = 5000.0;
  sim::RateTableSpec table;
  table.turns = 2;
  table.turn_rate_dps = 120.0;
  table.turn_ramp_s = 1.5;
  const sim::TableProfile profile = sim::table_profile(table);
  const double k3 = sensors::cubic_coefficient_per_dps2(a), K = 2.0e-3, h = 2.5e-3;
  const double dt = 1e-3;
  const auto n = static_cast<Eigen::Index>(profile.end_s / dt) + 1;
  Eigen::VectorXd t(n), V(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    t(i) = static_cast<double>(i) * dt;
    const double x = profile.rate_dps(t(i));
    V(i) = a.zero_rate_V + K * (x + k3 * x * x * x) * (x >= 0.0 ? 1.0 + h : 1.0 - h) + 1e-8 * x * x;
  }
  const RateTableProfile windows = rate_table_profile(profile);
  const calib::TurnsFit fit =
      calib::fit_turns(t, V, windows.turns, {{0.0, 0.0, windows.turns.front().t0_s}});
  const double truth = position_scale_truth_V_per_dps(K, a, table);
  EXPECT_NEAR(fit.scale_V_per_dps.value / truth - 1.0, 0.0, 1e-7);
  // The cubic's share, so the test could tell a truth that left it out.
  EXPECT_GT(truth / K - 1.0, 1e-3);
}

}  // namespace
}  // namespace gyrorig::pipeline
