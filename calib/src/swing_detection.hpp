#pragma once
// Where the pendulum swings, and step 8: its turning points, Ogata's identification and the
// paper's second-order model fitted to them.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "gyrorig/calib/pendulum_id.hpp"
#include "rest_periods.hpp"

namespace gyrorig::calib {

struct Swing {
  Eigen::Index begin = 0, end = 0;  // |omega| above threshold from begin to end - 1
  Eigen::Index motion_end = 0;      // where the next rest window starts (or the valid end)
  double peak_rate_dps = 0.0;       // largest |omega| outside the rest windows
};

// The swing: from the first to the last sample where |omega| exceeds min_rate_dps, outside
// the rest windows and the kernel_half samples at each end of the recording. Throws
// core::InputError when that spans less than 2 s.
Swing detect_swing(const Eigen::VectorXd& omega_dps, const std::vector<char>& at_rest,
                   Eigen::Index kernel_half, double fs_Hz, double min_rate_dps);

struct PendulumFit {
  std::vector<TurningPoint> turning_points;
  PendulumId pendulum;  // with the model's RMS errors filled in
  double release_t_s = 0.0;
  bool release_estimated = false;
  double release_angle_deg = 0.0;
  Eigen::VectorXd model_angle_deg;
};

struct PendulumSignals {
  const Eigen::VectorXd& t_s;
  const Eigen::VectorXd& angle_deg;           // unfiltered
  const Eigen::VectorXd& angle_filtered_deg;  // ZPLP
  const Eigen::VectorXd& omega_dps;           // ZPLP
};

// Step 8 over the swing. The release time, when not given, is half a damped period before
// the first turning point (the release is itself one); the release angle is the mean angle
// at rest before the release, else the model's.
PendulumFit fit_pendulum(const PendulumSignals& signals, const Swing& swing,
                         const RestSamples& rest, std::optional<double> release_t_s);

}  // namespace gyrorig::calib
