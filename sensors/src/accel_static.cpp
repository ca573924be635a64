#include "gyrorig/sensors/accel_static.hpp"

#include <algorithm>
#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/random.hpp"
#include "gyrorig/sensors/data_logger.hpp"
#include "gyrorig/sensors/sensors.hpp"

namespace gyrorig::sensors {

namespace {

constexpr std::array<const char*, 3> kAxis{"x", "y", "z"};

// A still board feeling force_I for the logger's n samples of slot (with the interpolation's
// neighbours), averaged like the pot's holds: about the first sample, so a hold on one ADC
// code has exactly zero spread.
std::pair<double, double> still_mean_std(const SuiteSpec& spec, const DataLogger& logger,
                                         double rate_Hz, const ChannelPlan& axis,
                                         const Eigen::Vector3d& force_I, Eigen::Index n,
                                         std::uint64_t seed, const std::string& stream) {
  const auto n_int =
      static_cast<Eigen::Index>(std::ceil(logger.true_time_s(n - 1, axis.slot) * rate_Hz)) + 3;
  MotionTruth m;
  m.rate_Hz = rate_Hz;
  m.t_s = Eigen::VectorXd::LinSpaced(n_int, 0.0, static_cast<double>(n_int - 1) / rate_Hz);
  m.theta_rad = Eigen::VectorXd::Zero(n_int);
  m.w_I_rad_s = Eigen::MatrixX3d::Zero(n_int, 3);
  m.f_I_m_s2 = force_I.transpose().replicate(n_int, 1);
  const Accelerometer accel(spec.board, axis.index, rate_Hz);
  const Eigen::VectorXd v = logger.record(accel.measure(m, seed, stream).V, axis.slot, n);
  const Eigen::ArrayXd d = v.array() - v[0];
  const double mean_d = d.mean();
  return {v[0] + mean_d, std::sqrt((d - mean_d).square().sum() / static_cast<double>(n - 1))};
}

Eigen::Index samples_for(const DataLogger& logger, double duration_s) {
  return std::max<Eigen::Index>(2, logger.sample_count(duration_s) - 1);
}

}  // namespace

std::vector<ChannelPlan> tilt_axes(const SuiteSpec& spec, const Eigen::Vector3d& pivot_I) {
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(pivot_I[a]) < std::abs(pivot_I[b]); });
  std::array<int, 2> plane{std::min(order[0], order[1]), std::max(order[0], order[1])};
  std::vector<ChannelPlan> out;
  const auto logged = logged_channels(spec);
  for (int a : plane) {
    const auto it = std::find_if(logged.begin(), logged.end(), [&](const ChannelPlan& c) {
      return c.kind == ChannelKind::kAccelerometer &&
             spec.board.accel.axes[static_cast<std::size_t>(c.index)].sense_axis == a;
    });
    if (it == logged.end()) {
      throw core::InputError(std::string("pot_static.accelerometer: the swing plane's axis ") +
                             kAxis[static_cast<std::size_t>(a)] +
                             " of the accelerometer is not logged (board.accel.axes." +
                             kAxis[static_cast<std::size_t>(a)] + ".logged)");
    }
    out.push_back(*it);
  }
  return out;
}

AccelStatic record_accel_static(const SuiteSpec& spec, double internal_rate_Hz, std::uint64_t seed,
                                const std::vector<PotStaticRow>& holds,
                                const StaticForceFn& force_I_m_s2, const Eigen::Vector3d& pivot_I,
                                double gravity_m_s2) {
  validate(spec, internal_rate_Hz);
  if (!spec.pot_static.accelerometer) {
    throw core::InputError("pot_static.accelerometer: not given");
  }
  const AccelTiltSpec& tilt = *spec.pot_static.accelerometer;
  const DataLogger logger(spec.logger, internal_rate_Hz);
  AccelStatic out;
  out.tilt_axes = tilt_axes(spec, pivot_I);
  const Eigen::Index n_hold = samples_for(logger, tilt.average_s);
  out.hold_samples = static_cast<int>(n_hold);
  const auto angles = pot_static_angles_deg(spec.pot_static);
  for (std::size_t r = 0; r < holds.size(); ++r) {
    const PotStaticRow& h = holds[r];
    const Eigen::Vector3d f = force_I_m_s2(h.true_angle_deg / kDegPerRad);
    const auto i = static_cast<std::size_t>(std::find(angles.begin(), angles.end(), h.angle_deg) -
                                            angles.begin());
    const std::string hold = "pot_static/" + std::to_string(h.trial) + "/" + std::to_string(i);
    std::array<double, 2> mean{}, sd{};
    for (std::size_t k = 0; k < 2; ++k) {
      const ChannelPlan& a = out.tilt_axes[k];
      std::tie(mean[k], sd[k]) =
          still_mean_std(spec, logger, internal_rate_Hz, a, f, n_hold, seed, hold + "/" + a.name);
    }
    out.hold_V.push_back(mean);
    out.hold_std_V.push_back(sd);
  }

  for (const auto& c : logged_channels(spec)) {
    if (c.kind == ChannelKind::kAccelerometer) out.axes.push_back(c);
  }
  const Eigen::Index n_face = samples_for(logger, tilt.six_position_hold_s);
  out.six_position_samples = static_cast<int>(n_face);
  core::RandomStream placement(seed, "accel_six_position", "placement");
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      SixPositionRow row;
      row.position = std::string(sign > 0.0 ? "+" : "-") + kAxis[static_cast<std::size_t>(axis)];
      std::array<double, 3> tilt_deg{};
      for (double& t : tilt_deg) t = tilt.six_position_setting_std_deg * placement.normal();
      // Gravity's reaction along +axis (or -axis) of the block, the board turned on it by
      // the placement error.
      const Eigen::Vector3d f = rotation_xyz_deg(tilt_deg).transpose() *
                                (sign * gravity_m_s2 * Eigen::Vector3d::Unit(axis));
      for (const auto& a : out.axes) {
        const auto [m, s] = still_mean_std(spec, logger, internal_rate_Hz, a, f, n_face, seed,
                                           "accel_six_position/" + row.position + "/" + a.name);
        row.V.push_back(m);
        row.std_V.push_back(s);
      }
      out.six_position.push_back(row);
    }
  }
  return out;
}

}  // namespace gyrorig::sensors
