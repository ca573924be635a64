#pragma once
#include <Eigen/Core>
#include <vector>

namespace gyrorig::sensors {

// What the sensors feel, on a uniform grid at the internal rate. sensors/ never sees
// Simbody: the app copies sim's TruthTrace into this.
struct MotionTruth {
  double rate_Hz = 0.0;
  double release_t_s = 0.0;
  Eigen::VectorXd t_s;
  Eigen::VectorXd theta_rad;   // pin angle, drives the potentiometer
  Eigen::MatrixX3d w_I_rad_s;  // IMU board-frame angular velocity (rows: samples)
  Eigen::MatrixX3d f_I_m_s2;   // IMU board-frame specific force
};

}  // namespace gyrorig::sensors
