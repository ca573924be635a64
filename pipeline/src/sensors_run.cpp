// The sensors of a trial: the suite and the logger on the physics, and what each gyro's
// calibration should find (truth.json's pivot_scale_V_per_dps and rest_zero_rate_V, from
// sensors/expected_calibration.hpp).
#include <cmath>
#include <stdexcept>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/tilt_files.hpp"
#include "gyrorig/pipeline/trial.hpp"
#include "gyrorig/sensors/expected_calibration.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sim/rate_table.hpp"

namespace gyrorig::pipeline {

namespace {

// The rig's axis in the board frame I: the pivot (z of the arm frame B), the third row of
// R_BI; on the rate table the table's axis (z of the platter), the third row of R_PI.
Eigen::Vector3d rig_axis_in_board(const scene::Scene& scene) {
  if (scene.table) {
    const auto r = sim::table_board_rotation(*scene.table);
    return {r[6], r[7], r[8]};
  }
  return sensors::rotation_xyz_deg(scene.rig.imu.mounting_rpy_deg).row(2).transpose();
}

io::GyroTruth gyro_truth(const scene::Scene& scene, const sensors::MotionTruth& m,
                         const sensors::ChannelPlan& c, double rest_drift_dps, double drift_dps) {
  const Eigen::Vector3d pivot = rig_axis_in_board(scene);
  const sensors::GyroExpectation e =
      sensors::expected_gyro_calibration(scene.sensors.board, c.index, m, pivot, rest_drift_dps);
  io::GyroTruth t;
  t.name = c.name;
  t.index = c.index;
  t.pivot_scale_V_per_dps = e.pivot_scale_V_per_dps;
  t.pivot_scale_at_reference_V_per_dps = e.pivot_scale_at_reference_V_per_dps;
  t.swing_temperature_C = e.swing_temperature_C;
  t.rest_drift_mean_dps = rest_drift_dps;
  t.drift_mean_dps = drift_dps;
  t.rest_zero_rate_V = e.rest_zero_rate_V;
  return t;
}

// The board at rest at each hold feels gravity alone, through its placement on the arm (and
// the platform's level error): sim's kinematics at zero rate.
sensors::AccelStatic accel_static(const scene::Scene& scene, double rate_Hz, std::uint64_t seed,
                                  const std::vector<sensors::PotStaticRow>& holds,
                                  const sim::ImuGeometry& imu) {
  const Eigen::Vector3d pivot =
      sensors::rotation_xyz_deg(scene.rig.imu.mounting_rpy_deg).row(2).transpose();
  const auto force = [&imu](double theta_rad) {
    const auto f = sim::imu_motion(imu, theta_rad, 0.0, 0.0).f_I_m_s2;
    return Eigen::Vector3d(f[0], f[1], f[2]);
  };
  const auto& g = imu.gravity_G_m_s2;
  return sensors::record_accel_static(scene.sensors, rate_Hz, seed, holds, force, pivot,
                                      std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
}

}  // namespace

SensorsResult record_sensors(const scene::Scene& scene, const sensors::MotionTruth& motion,
                             std::uint64_t seed, const sim::ImuGeometry* imu) {
  SensorsResult out;
  try {
    out.recording = sensors::record_suite(scene.sensors, motion, seed);
    out.pot_static = sensors::record_pot_static(scene.sensors, motion.rate_Hz, seed);
    if (scene.sensors.pot_static.accelerometer) {
      if (!imu) throw std::logic_error("record_sensors: the accelerometer's holds need the board");
      out.accel_static = accel_static(scene, motion.rate_Hz, seed, out.pot_static, *imu);
    }
  } catch (const core::InputError& e) {
    throw core::InputError(std::string("sensors.") + e.what() +
                           " (trial.internal_rate_Hz = " + std::to_string(motion.rate_Hz) + " Hz)");
  }
  const auto& rec = out.recording;
  for (std::size_t i = 0; i < rec.channels.size(); ++i) {
    const auto& c = rec.channels[i];
    if (c.kind != sensors::ChannelKind::kGyro) continue;
    out.gyro_truth.push_back(
        gyro_truth(scene, motion, c, rec.rest_drift_mean[i], rec.drift_mean[i]));
  }
  return out;
}

LabRecording lab_recording(const scene::Scene& scene, const SensorsResult& sensors) {
  const auto& rec = sensors.recording;
  LabRecording lab;
  lab.header.push_back("t_s");
  lab.columns["t_s"] = rec.t_s;
  for (std::size_t c = 0; c < rec.channels.size(); ++c) {
    const std::string name = rec.channels[c].name + "_V";
    lab.header.push_back(name);
    lab.columns[name] = rec.V.col(static_cast<Eigen::Index>(c));
  }
  if (rec.encoder) {
    const auto n = static_cast<Eigen::Index>(rec.encoder->counts.size());
    Eigen::VectorXd counts(n), flags(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      counts(i) = static_cast<double>(rec.encoder->counts[static_cast<std::size_t>(i)]);
      flags(i) = rec.encoder->overspeed[static_cast<std::size_t>(i)];
    }
    for (const char* name : {io::kEncoderCountsColumn, io::kEncoderOverspeedColumn}) {
      lab.header.push_back(name);
    }
    lab.columns[io::kEncoderCountsColumn] = counts;
    lab.columns[io::kEncoderOverspeedColumn] = flags;
  }
  // As the file would number them: the header is line 1.
  lab.line.resize(static_cast<std::size_t>(rec.t_s.size()));
  for (std::size_t i = 0; i < lab.line.size(); ++i) lab.line[i] = static_cast<long>(i) + 2;
  lab.meta = io::recording_meta(io::recording_json(scene, rec), io::kRecordingJson);
  lab.meta_name = io::kRecordingJson;
  const sensors::AccelStatic* accel = sensors.accel_static ? &*sensors.accel_static : nullptr;
  lab.pot_static = io::pot_static_table(sensors.pot_static, accel);
  if (accel) lab.six_position = io::six_position_table(*accel);
  lab.pot_static_name = io::kPotStaticCsv;
  return lab;
}

}  // namespace gyrorig::pipeline
