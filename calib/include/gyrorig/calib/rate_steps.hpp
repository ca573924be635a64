#pragma once
// The rate table's estimates the IEEE way (IEEE Std 952, rate-transfer test), from the
// recording and the commanded profile only: the commanded rates are a stated input, like the
// pot's static table, never the truth. docs/campaigns.md gives the formulas.
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "gyrorig/calib/estimate.hpp"

namespace gyrorig::calib {

// A step's stable window: the dwell at rate_dps with its ramp and the settle margin left out.
struct RateStepWindow {
  double rate_dps = 0.0;
  double t0_s = 0.0, t1_s = 0.0;
};

struct RateStepMean {
  double rate_dps = 0.0;
  double mean_V = 0.0;
  double std_error_V = 0.0;  // the window's sample scatter over sqrt(n): white noise alone
  Eigen::Index samples = 0;
  double residual_V = 0.0;  // mean minus the line at rate_dps
  double residual_ppm_fs = 0.0;
};

struct RateStepFit {
  // The least-squares line mean = scale * rate + bias over the steps (IEEE Std 952's scale
  // factor and bias). Their standard errors are the line's weights times the step means'
  // random scatter, measured about a cubic in rate (steps - 4 degrees of freedom) from six
  // steps up, so a gyro's nonlinearity, which the line's residuals also hold, is not counted
  // as random; below six steps the line's residuals (steps - 2). Intervals by Student's t.
  Estimate scale_V_per_dps;
  Estimate bias_V;
  double line_residual_std_V = 0.0;  // rms residual about the line, (steps - 2) dof
  double random_std_V = 0.0;         // the scatter the standard errors use
  double full_scale_output_V = 0.0;  // |scale| times the largest |rate|
  double max_residual_ppm_fs = 0.0;  // the largest |residual| over full-scale output
  std::vector<RateStepMean> steps;
};

// Throws core::InputError for a window with fewer than two samples or a non-finite sample
// in it, fewer than three steps, or fewer than two distinct rates.
RateStepFit fit_rate_steps(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                           const Eigen::Ref<const Eigen::VectorXd>& V,
                           const std::vector<RateStepWindow>& windows);

// Position mode: a move of whole turns, its window reaching into the rests either side
// (where the rate is zero, so the window's ends do not matter).
struct TurnWindow {
  double t0_s = 0.0, t1_s = 0.0;
  double angle_deg = 0.0;  // 360 N with the move's sign
};

struct TurnsFit {
  // integral of V over move m = scale * angle_m + bias * duration_m, solved over the moves
  // (exactly for two: out and back); free of the table's rate error, since the turns are
  // whole. Standard error from the output's white noise measured at the rests; with more
  // than two moves, from the moves' own residuals where those are larger (the bias's wander
  // between moves, which the rests cannot show), with their moves - 2 degrees of freedom.
  // Two moves carry no residual, so their interval is the white noise's alone.
  Estimate scale_V_per_dps;
  Estimate bias_V;
  double noise_V = 0.0;  // per-sample standard deviation at the rests
  std::vector<double> integral_Vs;
  int residual_dof = 0;  // moves - 2
  // Sum over the moves of residual^2 / duration, over residual_dof (V^2 s); NaN for two moves.
  // The rests' white noise gives noise_V^2 dt in its place.
  double residual_unit_V2s = std::numeric_limits<double>::quiet_NaN();
};

// `rests`: windows where the table stands still (the noise's scale). Throws core::InputError
// for fewer than two moves, moves whose angles and durations cannot separate scale from bias,
// a window without samples or a rest with fewer than two.
TurnsFit fit_turns(const Eigen::Ref<const Eigen::VectorXd>& t_s,
                   const Eigen::Ref<const Eigen::VectorXd>& V, const std::vector<TurnWindow>& moves,
                   const std::vector<RateStepWindow>& rests);

}  // namespace gyrorig::calib
