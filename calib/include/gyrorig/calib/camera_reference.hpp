#pragma once
// The camera as a third angle reference (issue 5): Kc from the optical tracker's angles in
// the integrated form, integral of (V - ZB) dt between two frame times = Kc * delta theta.
// Integrating the gyro instead of differentiating the optical angle needs no filter, gives
// no noise gain from a derivative of a 30 fps signal, and a gap (occluded frames) merely
// lengthens one interval instead of breaking a central difference.
#include <Eigen/Core>

#include "gyrorig/calib/estimate.hpp"

namespace gyrorig::calib {

struct CameraReferenceInput {
  Eigen::VectorXd frame_t_s;  // increasing, on the gyro's clock
  Eigen::VectorXd theta_deg;  // optical angle per frame; NaN where the tracker found no fix
  Eigen::VectorXd gyro_t_s;   // increasing
  Eigen::VectorXd gyro_V;
  double zero_bias_V = 0.0;  // ZB from the rest period (the main pipeline's)
  double delay_s = 0.0;      // gyro lag behind the true motion; its samples are moved back
};

struct CameraScale {
  Estimate kc_V_per_dps;
  // Bias during the swing minus ZB, absorbed by a T column as in the integrated form over
  // half swings (a g-sensitive gyro's bias moves when it swings).
  double zero_bias_offset_V = 0.0;
  Eigen::Index frames_used = 0;      // fixes that bound at least one interval
  Eigen::Index frames_rejected = 0;  // frames without a fix (NaN theta)
  Eigen::Index frames_outside = 0;   // fixes outside the gyro record
  Eigen::Index intervals = 0;
  double residual_rms_Vs = 0.0;
  // The residuals' two parts, estimated from their lag-0 and lag-1 autocovariances: gyro
  // noise integrated over an interval (variance gyro_noise_V2s * T) and the optical angle
  // noise of one fix times Kc (variance optical_noise_Vs^2), which consecutive intervals
  // share with opposite signs.
  double gyro_noise_V2s = 0.0;
  double optical_noise_Vs = 0.0;
  double tau_intervals = 1.0;  // the residuals' integrated autocorrelation time (>= 1)
  // Kc's standard error in its two parts, whose squares sum to its square: the gyro's noise
  // integrated over the intervals, which every Kc from these samples shares, and the optical
  // fixes' own. With the fixes' noise alone the split errs toward the gyro's part: that noise
  // telescopes out of Kc, the sampling error it leaves in the gyro's moment does not.
  double kc_gyro_std_V_per_dps = 0.0;
  double kc_optical_std_V_per_dps = 0.0;
  // The scale at zero rate: Kc of I_j = Kc dtheta_j + c J_j + e T_j, J_j the interval's
  // integral of omega^3 (omega the gyro's own rate from the line), the gyro's cubic bend fitted
  // beside the line as calibrate's zero-rate scale does against the pot (zero_rate_scale.hpp),
  // with its standard error's two parts as the line's. NaN where that fit cannot be had (the
  // corrected normal matrix not positive definite); the line is given all the same.
  Estimate zero_rate_kc_V_per_dps;
  double zero_rate_kc_gyro_std_V_per_dps = 0.0;
  double zero_rate_kc_optical_std_V_per_dps = 0.0;
  double cubic_V_per_dps3 = 0.0;  // c
};

// Integral over [a, b] of the piecewise-linear interpolant of (t, y): exact for the
// trapezoid rule on the samples inside plus the two partial end pieces. Needs
// t(0) <= a <= b <= t(last).
double integrate_linear(const Eigen::Ref<const Eigen::VectorXd>& t,
                        const Eigen::Ref<const Eigen::VectorXd>& y, double a, double b);

// Least squares of I_j = Kc * dtheta_j + e * T_j over the intervals between consecutive
// fixes inside the gyro record (ZB's own error is a constant, so e absorbs it too). The
// residuals are not white: each fix's angle noise enters two neighbouring intervals with
// opposite signs (lag-1 correlation -1/2 where it dominates), and because dtheta changes
// little from one interval to the next that noise nearly telescopes out of Kc. An OLS or
// effective-sample-size SE would overstate the error many times, so the SE is the sandwich
// N^-1 X' Omega X N^-1 with Omega the tridiagonal covariance of that structure (diagonal
// q T_j + 2 a, off-diagonal -a), q and a from the residuals' lag-0 and lag-1 autocovariances.
// The same a = Kc^2 s_n^2 corrects the errors-in-variables bias the angle noise s_n puts on
// Kc (-2 s_n^2 / mean(dtheta^2)).
// It assumes the gyro noise decorrelates within a frame interval (its bandwidth is far above
// the frame rate) and the tracker's random errors are independent from frame to frame;
// errors that persist over several frames (the tracker's sub-pixel angle error) scale the
// variance by the residuals' integrated autocorrelation time tau (Geyer, >= 1), the
// effective-sample-size correction, valid as dtheta changes slowly against that correlation.
// A gyro nonlinearity is a property of the gyro, not an error of the fit: Kc is then the best
// line over the swing's rates, as for the potentiometer methods. Throws core::InputError
// for fewer than 10 intervals, mismatched sizes or no swing (dtheta all ~0).
CameraScale camera_scale(const CameraReferenceInput& input);

}  // namespace gyrorig::calib
