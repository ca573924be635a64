#pragma once
// The delay between the gyro and the potentiometer reference (the gyro's own low-pass, the
// logger's channel skew), from their cross-correlation, and its compensation.
#include <Eigen/Core>

namespace gyrorig::calib {

// Lag d (samples, fractional) maximizing the magnitude of the correlation coefficient between
// ref over samples [begin, end) and sig shifted by d, for |d| <= max_lag; refined by a
// parabola through the peak and its neighbours. d > 0: the signal lags the reference.
double estimate_delay_samples(const Eigen::Ref<const Eigen::VectorXd>& ref,
                              const Eigen::Ref<const Eigen::VectorXd>& sig, Eigen::Index begin,
                              Eigen::Index end, Eigen::Index max_lag);

// y[i] = x(i + d) by four-point Lagrange interpolation, held at the ends: undoes a lag of d
// samples.
Eigen::VectorXd advance_signal(const Eigen::Ref<const Eigen::VectorXd>& x, double d_samples);

}  // namespace gyrorig::calib
