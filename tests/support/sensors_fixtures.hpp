#pragma once
// Synthetic motion for the sensors tests: a board held still, or a decaying swing of the
// pendulum with exact closed-form rates and specific forces (sensors/ only needs the truth).
#include <Eigen/Geometry>
#include <cmath>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sensors/motion_truth.hpp"
#include "gyrorig/sensors/sensors.hpp"

namespace gyrorig::testing {

// The rig's default board mounting: +y_I along the pivot axis (rig_spec.hpp).
inline Eigen::Matrix3d default_mounting() { return sensors::rotation_xyz_deg({-90.0, 0.0, 180.0}); }

// Held still for duration_s, feeling specific force f_I (default: +1 g along z, the board's
// attitude at rest on the arm).
inline sensors::MotionTruth static_motion(double rate_Hz, double duration_s,
                                          const Eigen::Vector3d& f_I = {0.0, 0.0, 9.80665}) {
  const auto n = static_cast<Eigen::Index>(std::floor(duration_s * rate_Hz + 1e-9)) + 1;
  sensors::MotionTruth m;
  m.rate_Hz = rate_Hz;
  m.release_t_s = duration_s;  // never released
  m.t_s = Eigen::VectorXd::LinSpaced(n, 0.0, static_cast<double>(n - 1)) / rate_Hz;
  m.theta_rad = Eigen::VectorXd::Zero(n);
  m.w_I_rad_s = Eigen::MatrixX3d::Zero(n, 3);
  m.f_I_m_s2 = f_I.transpose().replicate(n, 1);
  return m;
}

struct Swing {
  double rate_Hz = 2000.0;
  double duration_s = 12.0;
  double release_t_s = 2.0;
  double release_deg = -40.0;
  double frequency_Hz = 0.8;
  double decay_s = 6.0;
  double distance_m = 0.3;  // board centre from the pivot
  Eigen::Matrix3d R_BI = default_mounting();
};

// theta = A exp(-s / T) cos(2 pi f s), s = t - release (A before the release).
inline sensors::MotionTruth swing_motion(const Swing& w) {
  const auto n = static_cast<Eigen::Index>(std::floor(w.duration_s * w.rate_Hz + 1e-9)) + 1;
  sensors::MotionTruth m;
  m.rate_Hz = w.rate_Hz;
  m.release_t_s = w.release_t_s;
  m.t_s = Eigen::VectorXd::LinSpaced(n, 0.0, static_cast<double>(n - 1)) / w.rate_Hz;
  m.theta_rad.resize(n);
  m.w_I_rad_s.resize(n, 3);
  m.f_I_m_s2.resize(n, 3);
  const double a = w.release_deg / sensors::kDegPerRad, om = 2.0 * core::kPi * w.frequency_Hz;
  const double lam = 1.0 / w.decay_s;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double s = m.t_s[k] - w.release_t_s;
    double th = a, thd = 0.0, thdd = 0.0;
    if (s > 0.0) {
      const double e = std::exp(-lam * s), c = std::cos(om * s), sn = std::sin(om * s);
      th = a * e * c;
      thd = a * e * (-lam * c - om * sn);
      thdd = a * e * ((lam * lam - om * om) * c + 2.0 * lam * om * sn);
    }
    m.theta_rad[k] = th;
    const Eigen::Vector3d w_B(0.0, 0.0, thd);
    // Board centre at d along -y_B; ground acceleration minus gravity (0, -9.81, 0).
    const double d = w.distance_m;
    const Eigen::Vector3d acc_G(d * (thdd * std::cos(th) - thd * thd * std::sin(th)),
                                d * (thdd * std::sin(th) + thd * thd * std::cos(th)), 0.0);
    const Eigen::Vector3d f_G = acc_G + Eigen::Vector3d(0.0, 9.81, 0.0);
    const Eigen::Matrix3d R_GB = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    m.w_I_rad_s.row(k) = (w.R_BI.transpose() * w_B).transpose();
    m.f_I_m_s2.row(k) = (w.R_BI.transpose() * R_GB.transpose() * f_G).transpose();
  }
  return m;
}

// theta dot of swing_motion, for comparisons.
inline double swing_rate_rad_s(const Swing& w, double t) {
  const double s = t - w.release_t_s;
  if (s <= 0.0) return 0.0;
  const double a = w.release_deg / sensors::kDegPerRad, om = 2.0 * core::kPi * w.frequency_Hz;
  const double lam = 1.0 / w.decay_s;
  return a * std::exp(-lam * s) * (-lam * std::cos(om * s) - om * std::sin(om * s));
}

}  // namespace gyrorig::testing
