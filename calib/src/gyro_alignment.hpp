#pragma once
// The gyro through the same ZPLP as the reference, and moved back by its delay behind it, so
// that V and omega are compared at the same instants.
#include <Eigen/Core>

#include "gyrorig/calib/calibrate.hpp"
#include "swing_detection.hpp"

namespace gyrorig::calib {

struct AlignedGyro {
  Eigen::VectorXd filtered;          // through the ZPLP
  Eigen::VectorXd filtered_aligned;  // `filtered` advanced by the delay
  Eigen::VectorXd raw_aligned;       // the unfiltered V advanced by the delay
  double delay_s = 0.0;              // 0 when not compensated
};

// The delay from the cross-correlation with omega_dps over the swing, searched up to
// options.max_delay_s; without options.compensate_delay the aligned signals are the
// unshifted ones.
AlignedGyro align_gyro(const Eigen::VectorXd& V, const ZplpDesign& zplp,
                       const Eigen::VectorXd& omega_dps, const Swing& swing,
                       const CalibrationOptions& options);

}  // namespace gyrorig::calib
