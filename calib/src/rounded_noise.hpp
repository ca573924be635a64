#pragma once
// The white noise a swing adds to a gyro's output, read from the rest windows of an ADC that
// rounds it. At rest the output sits at one place within a code, and the rounded noise's
// variance there is not the swing's: at sigma = 0.44 LSB it is 0.934 to 1.066 of
// sigma^2 + lsb^2 / 12 depending on the place. In the swing the output crosses many codes, and
// its rounding is white noise of lsb^2 / 12 beside the analog sigma^2 (docs/calibrate.md,
// "Cramer-Rao bound"). So the analog sigma is fitted to the rest's counts of codes, the place
// of each window with it, and the rounding added back as the swing has it.
#include <Eigen/Core>
#include <vector>

namespace gyrorig::calib {

struct RoundedNoise {
  double analog_variance = 0.0;  // sigma^2 of the noise before the ADC, in the signal's unit^2
  double swing_variance = 0.0;   // analog_variance + lsb^2 / 12
  bool fitted = false;           // false: the rest's own scatter, unfitted (see below)
};

// The maximum-likelihood sigma of N(mu_w, sigma^2) rounded to the codes of step `lsb`, with one
// mu_w per window (the windows' places differ) and sigma shared. The normal's rounding has a
// log-concave likelihood in (mu / sigma, 1 / sigma) (an ordered probit's), so the profile in
// sigma has one maximum and both are found by bisection on the sign of the score, which,
// unlike the likelihood itself, stays resolved to the last bits at the maximum.
//
// Not fitted, the scatter about each window's mean pooled over the windows, never below
// lsb^2 / 12, as the swing variance (the analog variance that less lsb^2 / 12): when lsb is
// not above 0; when the scatter is a code or more (the place's effect is then below 1e-8 of
// the variance: its terms fall as exp(-2 pi^2 sigma^2 / lsb^2)); when the samples are not on
// one grid of step lsb (averaged, or a different ADC); when a window spans 59 codes or more
// (a spike no normal under a code explains); or when no window has two samples.
RoundedNoise rounded_noise(const Eigen::VectorXd& raw,
                           const std::vector<std::vector<Eigen::Index>>& windows, double lsb);

}  // namespace gyrorig::calib
