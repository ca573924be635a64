// The as-built truth of the rate table's figures of merit (docs/campaigns.md).
#include "gyrorig/pipeline/rate_figures_truth.hpp"

#include <algorithm>
#include <cmath>

#include "gyrorig/calib/rate_figures.hpp"
#include "gyrorig/core/units.hpp"
#include "gyrorig/pipeline/rate_table.hpp"
#include "gyrorig/sensors/lowpass_filter.hpp"
#include "gyrorig/sensors/sensors.hpp"

namespace gyrorig::pipeline {

namespace {

// Noiseless step means at the commanded rates: the transfer line_scale_truth_V_per_dps takes,
// and the g-sensitivity's output under the centripetal specific force -omega^2 arm (the
// cubic's action on that 0.01 deg/s left out: 1e-7 of it).
std::vector<calib::RateStepMean> step_means(const sensors::GyroAxisSpec& axis,
                                            double zero_rate_scale_V_per_dps,
                                            const Eigen::Vector3d& g_board_dps_per_g,
                                            const Eigen::Vector3d& arm_board_m,
                                            const std::vector<calib::RateStepWindow>& steps) {
  const double k3 = sensors::cubic_coefficient_per_dps2(axis);
  const double half_asymmetry = 0.5e-6 * axis.scale_asymmetry_ppm;
  const double g_per_rad2_s2 = g_board_dps_per_g.dot(-arm_board_m) / sensors::kStandardGravity_m_s2;
  std::vector<calib::RateStepMean> means;
  for (const auto& w : steps) {
    const double x = w.rate_dps, omega = x / core::kDegPerRad;
    calib::RateStepMean m;
    m.rate_dps = x;
    m.mean_V = axis.zero_rate_V +
               zero_rate_scale_V_per_dps * (x + k3 * x * x * x) *
                   (x >= 0.0 ? 1.0 + half_asymmetry : 1.0 - half_asymmetry) +
               axis.scale_V_per_dps * g_per_rad2_s2 * omega * omega;
    means.push_back(m);
  }
  return means;
}

// The sensing vector and the chip's g-sensitivity, both in the board's frame.
struct BoardVectors {
  Eigen::Vector3d sensing, g_dps_per_g;
};
BoardVectors board_vectors(const sensors::GyroAxisSpec& axis,
                           const std::array<double, 3>& misalignment_deg) {
  const auto& g = axis.g_sensitivity_dps_per_g;
  return {sensors::sensing_vector(axis.sense_axis, axis.cross_axis_pct, misalignment_deg),
          sensors::rotation_xyz_deg(misalignment_deg) * Eigen::Vector3d(g[0], g[1], g[2])};
}

}  // namespace

RateFiguresTruth sensor_figures_truth(const sensors::GyroAxisSpec& axis,
                                      const std::array<double, 3>& misalignment_deg) {
  const BoardVectors v = board_vectors(axis, misalignment_deg);
  const int own = axis.sense_axis;
  RateFiguresTruth t;
  t.T_row = v.sensing / v.sensing(own);
  t.T_row(own) = 1.0;
  for (int u = 0; u < 3; ++u) {
    t.g_sensitivity_dps_per_g[std::size_t(u)] = v.g_dps_per_g(u) / v.sensing(own);
  }
  // deg/s/sqrt(Hz) is deg/sqrt(s), and 1 sqrt(s) = sqrt(h) / 60.
  t.angle_random_walk_deg_per_rth = 60.0 * axis.noise_density_dps_per_rtHz;
  t.bias_instability_dps = axis.bias_instability_dps;
  return t;
}

namespace {

// The impulse response of the gyro's output filter and the logger's anti-alias filter in
// turn, at the internal rate, long enough for the slower to decay to e^-40 (bounded: a
// corner of 0.01 Hz at 10 kHz is 6.4e6 samples).
Eigen::VectorXd filters_impulse_response(const sensors::GyroAxisSpec& axis,
                                         const sensors::LoggerSpec& logger, double rate_Hz) {
  const sensors::LowPassFilter gyro(axis.lpf, rate_Hz, "lpf");
  const sensors::LowPassFilter alias(logger.anti_alias, rate_Hz, "logger.anti_alias");
  double slowest_Hz = std::numeric_limits<double>::infinity();
  if (gyro.active()) slowest_Hz = std::min(slowest_Hz, axis.lpf.corner_Hz);
  if (alias.active()) slowest_Hz = std::min(slowest_Hz, logger.anti_alias.corner_Hz);
  const double decay =
      std::isinf(slowest_Hz) ? 0.0 : 40.0 * rate_Hz / (2.0 * core::kPi * slowest_Hz);
  const auto n = static_cast<Eigen::Index>(std::min(1e7, std::ceil(decay) + 2.0));
  Eigen::VectorXd h = Eigen::VectorXd::Zero(std::max<Eigen::Index>(n, 2));
  h(1) = 1.0;  // x[0] = 0: the filters start at rest
  gyro.apply(h);
  alias.apply(h);
  return h;
}

// sum over m of R_h(m D), both signs: the pairs of h's samples whose lag is a multiple of D
// are the pairs within one residue class mod D, so it is sum_j (sum_{i = j mod D} h_i)^2, in
// one pass over h (a slow filter's long response costs n, not n^2 / D).
double decimated_autocorrelation_sum(const Eigen::VectorXd& h, Eigen::Index D) {
  Eigen::VectorXd folded = Eigen::VectorXd::Zero(D);
  for (Eigen::Index i = 0; i < h.size(); ++i) folded(i % D) += h(i);
  return folded.squaredNorm();
}

}  // namespace

double logged_angle_random_walk_deg_per_rth(const sensors::GyroAxisSpec& axis,
                                            const sensors::LoggerSpec& logger,
                                            double internal_rate_Hz, double scale_V_per_dps) {
  const Eigen::VectorXd h = filters_impulse_response(axis, logger, internal_rate_Hz);
  const auto D = static_cast<Eigen::Index>(
      std::max(1.0, std::round(internal_rate_Hz / logger.sample_rate_Hz)));
  const double sum = decimated_autocorrelation_sum(h, D);
  const double N = axis.noise_density_dps_per_rtHz;
  const double white = N * N * double(D) * sum;
  const double lsb_V = (logger.input_max_V - logger.input_min_V) / std::ldexp(1.0, logger.adc_bits);
  const double lsb_dps = lsb_V / std::abs(scale_V_per_dps);
  const double rounding = lsb_dps * lsb_dps / 12.0 / logger.sample_rate_Hz;
  return 60.0 * std::sqrt(white + rounding);
}

RateFiguresTruth rate_figures_truth(const sensors::GyroAxisSpec& axis,
                                    const std::array<double, 3>& misalignment_deg,
                                    const std::vector<calib::RateStepWindow>& steps,
                                    const RateFiguresConditions& conditions) {
  const BoardVectors v = board_vectors(axis, misalignment_deg);
  RateFiguresTruth t = sensor_figures_truth(axis, misalignment_deg);
  t.zero_rate_scale_V_per_dps = std::isnan(conditions.own_axis_scale_V_per_dps)
                                    ? axis.scale_V_per_dps * v.sensing(axis.sense_axis)
                                    : conditions.own_axis_scale_V_per_dps;
  t.line_scale_V_per_dps = line_scale_truth_V_per_dps(t.zero_rate_scale_V_per_dps, axis, steps);
  // The figures by the estimate's own functions, so "by the same definition" holds exactly.
  const auto means =
      step_means(axis, t.zero_rate_scale_V_per_dps, v.g_dps_per_g, conditions.arm_board_m, steps);
  t.polynomial = calib::fit_rate_polynomial(means, conditions.degree, 0.0);
  t.nonlinearity_ppm_fs = calib::nonlinearity(t.polynomial).ppm_fs.value;
  t.asymmetry_ppm = calib::scale_asymmetry(means, 0.0).ppm.value;
  return t;
}

}  // namespace gyrorig::pipeline
