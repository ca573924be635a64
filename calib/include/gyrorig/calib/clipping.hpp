#pragma once
// Clipped and saturated gyro samples: the gyro's rails, its rate saturation and the ADC's end
// codes all cut the swing's peaks flat at one level. A decaying swing reaches its largest
// output once (the next peak of that sign is lower by the damping), so the same extreme level
// held in several separate runs is a flat top, not a peak. Samples there say only "at least
// this much" and bias every fit low, so the calibration leaves the swing before the last of
// them out (calibrate.cpp), or refuses when too little is left.
#include <Eigen/Core>
#include <string>

namespace gyrorig::calib {

struct Clipping {
  Eigen::Index samples = 0;   // samples on a flat top (high or low)
  Eigen::Index runs = 0;      // separate flat-top runs
  Eigen::Index last = -1;     // index of the last clipped sample (-1: none)
  Eigen::Index excluded = 0;  // swing samples left out of the fits (set by the calibration)
  std::string reason;         // "" when none; otherwise the levels and counts, one line
  bool found() const { return samples > 0; }
};

// A level (the largest or the smallest output, within 1.5 ADC steps or 0.1 mV) is a flat top
// when it is held in at least min_runs separate runs of at least min_run_samples samples.
Clipping detect_clipping(const Eigen::VectorXd& V, double lsb_V, Eigen::Index min_run_samples = 3,
                         Eigen::Index min_runs = 3);

}  // namespace gyrorig::calib
