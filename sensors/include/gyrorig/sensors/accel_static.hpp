#pragma once
// The board's accelerometer as an inclinometer for the static pot calibration: at each static
// hold the board sits still at the held angle and its two axes spanning the swing plane are
// logged and averaged like the pot; before that, the six-position pre-calibration lays the
// board on each face of a square block (+1 g and -1 g along each axis), from which each
// axis' zero-g output and sensitivity vector follow (docs/sensors.md, docs/calibrate.md).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gyrorig/sensors/suite.hpp"
#include "gyrorig/sensors/suite_spec.hpp"

namespace gyrorig::sensors {

// The specific force (m/s^2) in the board frame I with the pendulum at rest at theta_rad.
using StaticForceFn = std::function<Eigen::Vector3d(double theta_rad)>;

// One face of the six-position pre-calibration: gravity along +axis or -axis of the board.
struct SixPositionRow {
  std::string position;       // "+x", "-x", "+y", "-y", "+z", "-z"
  std::vector<double> V;      // per logged accelerometer axis (AccelStatic::axes): the mean
  std::vector<double> std_V;  // and the sample standard deviation over the face's samples
};

struct AccelStatic {
  // The two logged axes spanning the swing plane (the board axes least along the pivot), in
  // axis order: pot_static.csv's accelerometer columns.
  std::vector<ChannelPlan> tilt_axes;
  std::vector<std::array<double, 2>> hold_V, hold_std_V;  // per pot_static row, per tilt axis
  int hold_samples = 0;
  std::vector<ChannelPlan> axes;  // every logged accelerometer axis (the six-position columns)
  std::vector<SixPositionRow> six_position;
  int six_position_samples = 0;
};

// The tilt axes for a board whose pivot axis (unit, board frame) is pivot_I: the two board
// axes with the smallest |component| along it. Throws core::InputError when one of them is
// not logged.
std::vector<ChannelPlan> tilt_axes(const SuiteSpec& spec, const Eigen::Vector3d& pivot_I);

// Needs spec.pot_static.accelerometer. The holds are record_pot_static's rows (their true
// angles); gravity_m_s2 is the local g of the bench. Streams: per hold (seed,
// "pot_static/<trial>/<angle index>/<channel>", "white"); per face (seed,
// "accel_six_position/<position>/<channel>", "white") and (seed, "accel_six_position",
// "placement"). The pot's streams are untouched, so the pot's bytes do not move.
AccelStatic record_accel_static(const SuiteSpec& spec, double internal_rate_Hz, std::uint64_t seed,
                                const std::vector<PotStaticRow>& holds,
                                const StaticForceFn& force_I_m_s2, const Eigen::Vector3d& pivot_I,
                                double gravity_m_s2);

}  // namespace gyrorig::sensors
