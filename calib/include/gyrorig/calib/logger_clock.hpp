#pragma once
// The logger's clock measured against an outside one (issue 20, item 8). A logger whose
// crystal runs 1 % slow stamps each sample 1 % early, so every rate differentiated or
// integrated in its time reads 1 % off and every Kc with it; nothing inside the recording can
// show it, because the logger's clock is the recording's only time base and the pendulum's
// period is measured, not known. A camera that stamps its frames on its own clock sees the
// same motion: fitting the camera's angle to the pot's voltage through an affine map of the
// camera's time into the logger's gives the logger's rate against the camera's.
#include <Eigen/Core>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::calib {

struct ClockFitInput {
  Eigen::VectorXd frame_t_s;  // the outside clock's time of each frame, increasing
  Eigen::VectorXd theta_deg;  // the angle seen in each frame; NaN where there is no fix
  Eigen::VectorXd t_s;        // the logger's time stamps, uniform and increasing
  Eigen::VectorXd pot_V;      // the potentiometer at t_s: any affine map of the angle will do
};

// t_logger = offset_s + rate * t_outside over the frames' span. `rate` below 1: the logger's
// clock runs slow; its rate error is (rate - 1) * 1e6 ppm.
struct LoggerClock {
  double offset_s = 0.0;
  double rate = 1.0;
  double rate_std = 0.0;  // standard uncertainty of `rate`
  Eigen::Index frames_used = 0;
  Eigen::Index frames_rejected = 0;  // no fix, outside the recording, or an outlier
  double residual_rms_deg = 0.0;
  double tau_frames = 1.0;  // the residuals' integrated autocorrelation time (>= 1)
  double rate_error_ppm() const { return (rate - 1.0) * 1e6; }
};

// Least squares of theta_k = alpha + beta * pot(offset + rate * frame_t_k) over the frames
// with a fix, pot() the cubic Hermite interpolant of the samples (its error at a logger's
// 100 Hz is micro-degrees on a swing, far below a tracker's noise), by Gauss-Newton from the
// best of a grid over offsets and rates within +-kMaxClockError (a swing's periods make the
// sum of squares many-valleyed, so a local start would lock onto a wrong cycle). Frames whose
// residual exceeds 6 robust standard deviations and a thousandth of the frames' angle spread
// (a tracker's wrong fix) are dropped once and
// the fit repeated. The standard error is the Gauss-Newton covariance scaled by the
// residuals' integrated autocorrelation time (a tracker's sub-pixel error persists over
// frames). The pot's nonlinearity leaves a residual even in time; it is symmetric over a
// swing, so it widens the interval instead of shifting the rate.
// Throws core::InputError for fewer than 20 fixed frames inside the recording, frames that do
// not move (no swing to time) or a fit that does not explain the frames (its residual above a
// tenth of the frames' angle spread: they are of another trial).
inline constexpr double kMaxClockError = 0.03;
LoggerClock fit_logger_clock(const ClockFitInput& input);

// The input moved onto the outside clock: every time (samples, rest periods, release)
// t -> (t - offset) / rate, so the rates differentiated and integrated in it are true to that
// clock. The samples stay uniform. The fit's relative uncertainty goes with it, for the budget
// (degrees of freedom: the frames' effective number less the fit's four parameters).
CalibrationInput on_outside_clock(const CalibrationInput& input, const LoggerClock& clock);

}  // namespace gyrorig::calib
