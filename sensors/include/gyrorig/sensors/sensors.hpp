#pragma once
// One class per sensor. Each takes its parameter struct (validated on construction:
// core::InputError) and has three separate steps, as Drake keeps a continuous sensor apart from its
// sampler:
//   ideal_V():   the ideal transfer of the truth, every error off (what the tests compare to);
//   measure():   the analog output with the full error model, at the internal rate, noise
//                generated there and passed through the sensor's own filter;
//   sampling:    left to DataLogger (data_logger.hpp).
// Every random term draws from its own stream (scene seed, sensor name, term).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sensors/lowpass_filter.hpp"
#include "gyrorig/sensors/motion_truth.hpp"
#include "gyrorig/sensors/noise.hpp"
#include "gyrorig/sensors/suite_spec.hpp"

namespace gyrorig::sensors {

inline constexpr double kStandardGravity_m_s2 = 9.80665;  // the "g" of accelerometer data
using core::kDegPerRad;

// Body-fixed x-y-z rotation R = Rx(a) Ry(b) Rz(c) (Simbody's BodyRotationSequence XYZ), angles
// in degrees; column i is the rotated frame's axis i in the original frame.
Eigen::Matrix3d rotation_xyz_deg(const std::array<double, 3>& angles_deg);

// The vector in the board frame that a chip axis responds to: the package misalignment applied
// to (unit axis + cross-axis fractions). Its dot product with a board-frame vector is what the
// axis senses; its length differs from 1 by the cross-axis terms.
Eigen::Vector3d sensing_vector(int sense_axis, const std::array<double, 3>& cross_axis_pct,
                               const std::array<double, 3>& misalignment_deg);

// An analog output at the internal rate and the slow part of its error.
struct AnalogOutput {
  Eigen::VectorXd V;      // volts at the internal rate
  Eigen::VectorXd drift;  // the slow random bias in the sensor's input unit (deg/s) or empty
};

// The pivot potentiometer and its differential op-amp stage.
class Potentiometer {
 public:
  Potentiometer(const PotentiometerSpec& pot, const OpAmpSpec& opamp, double rate_Hz);

  const PotentiometerSpec& pot() const { return pot_; }
  const OpAmpSpec& opamp() const { return opamp_; }

  // Wiper position as a fraction of the track (offset, linearity error, end stops).
  double wiper_fraction(double theta_rad) const;
  // The true static transfer: offset, linearity, op-amp gain and offset, rails; no noise.
  double static_V(double theta_rad) const;
  // Every error off: output_offset + gain (supply (0.5 + theta / travel) - reference).
  double ideal_V(double theta_rad) const;

  // Stream names: (seed, name, "wiper") and (seed, name, "opamp_input").
  AnalogOutput measure(const Eigen::VectorXd& theta_rad, std::uint64_t seed,
                       const std::string& name = "pot") const;

 private:
  PotentiometerSpec pot_;
  OpAmpSpec opamp_;
  double rate_Hz_;
  LowPassFilter lpf_;
};

// The cubic k of an output's nonlinearity, rate + k rate^3 (1/(deg/s)^2): what a datasheet's
// best-straight-line nonlinearity of nonlinearity_pct_fs % of full_scale_dps means.
double cubic_coefficient_per_dps2(const GyroAxisSpec& axis);

// One output of a rate gyro on the board.
class RateGyro {
 public:
  RateGyro(const BoardSpec& board, int axis_index, double rate_Hz);

  const GyroAxisSpec& axis() const { return axis_; }
  const std::string& name() const { return name_; }  // channel: <board>_gyro_<output>
  // Noise streams are named after the sensed chip axis (<board>_gyro_<x|y|z>), so an
  // amplified output (x45) shares the rate noise of the output it amplifies (x).
  const std::string& noise_name() const { return noise_name_; }
  const Eigen::Vector3d& sensing_vector() const { return sense_; }
  const FlickerBank& flicker() const { return bank_; }

  // Every error off: zero_rate_V + scale_V_per_dps * (w_I along the nominal axis, in deg/s).
  Eigen::VectorXd ideal_V(const MotionTruth& m) const;
  // The rate the element feels, deg/s: body rate onto the sensing vector plus g-sensitivity.
  Eigen::VectorXd sensed_rate_dps(const MotionTruth& m) const;
  AnalogOutput measure(const MotionTruth& m, std::uint64_t seed) const;

 private:
  GyroAxisSpec axis_;
  std::string name_, noise_name_;
  double rate_Hz_;
  double temperature_C_, ramp_C_per_s_, reference_C_;
  Eigen::Vector3d sense_;
  Eigen::Vector3d g_sens_I_;  // deg/s per (m/s^2) of specific force in the board frame
  FlickerBank bank_;
  LowPassFilter lpf_;
};

// One axis of the board's accelerometer.
class Accelerometer {
 public:
  Accelerometer(const BoardSpec& board, int axis_index, double rate_Hz);

  const AccelAxisSpec& axis() const { return axis_; }
  const std::string& name() const { return name_; }  // <board>_accel_<output>
  const Eigen::Vector3d& sensing_vector() const { return sense_; }

  // Every error off: zero_g_V + scale_V_per_g * (f_I along the nominal axis, in g).
  Eigen::VectorXd ideal_V(const MotionTruth& m) const;
  // Noise stream (seed, stream, "white"); the swing's stream is the channel's name.
  AnalogOutput measure(const MotionTruth& m, std::uint64_t seed) const;
  AnalogOutput measure(const MotionTruth& m, std::uint64_t seed, const std::string& stream) const;

 private:
  AccelAxisSpec axis_;
  std::string name_;
  double rate_Hz_;
  Eigen::Vector3d sense_;
  LowPassFilter lpf_;
};

}  // namespace gyrorig::sensors
