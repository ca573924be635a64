#pragma once
// A gyro's noise from a rest window (IEEE Std 952's Allan variance analysis): the angle
// random walk fitted beside the flicker floor and the bias instability read at the floor, off
// the overlapping Allan deviation of the output in deg/s, each with its chi-square interval.
// docs/campaigns.md, "The noise in the certificate".
#include <Eigen/Core>
#include <vector>

#include "gyrorig/calib/estimate.hpp"
#include "gyrorig/core/allan.hpp"

namespace gyrorig::calib {

struct RestNoise {
  // N in deg/sqrt(h): white rate noise of density N (deg/s/sqrt(Hz) = deg/sqrt(s)) gives the
  // Allan variance N^2 / tau and a flicker floor adds about F^2 at every tau (IEEE Std 952),
  // so N is fitted beside the floor (F^2 + G ln tau: a band-limited flicker still rises at
  // short tau) by weighted least squares over tau_lo ... tau_hi: from the shortest cluster the
  // output filter's correlation of neighbouring samples leaves unshaped (3 samples at least)
  // over a factor 20 in tau, or to the curve's lowest point if nearer. 1 sqrt(s) = sqrt(h) / 60.
  // Its interval is from the fit's variance under the overlapping points' covariance
  // (Satterthwaite degrees of freedom, a chi-square interval); its coverage is tested by Monte
  // Carlo (tests/calib_rest_noise_test.cpp).
  Estimate angle_random_walk_deg_per_rth;
  double angle_random_walk_tau_lo_s = 0.0, angle_random_walk_tau_hi_s = 0.0;
  // 60 sigma(tau = 1 s) (the nearest whole number of samples), white-noise degrees of
  // freedom: the ARW alone only when the floor is far under the white term at 1 s, else
  // sqrt(N^2 + F^2) (the IDG-300's floor is twice its white term there).
  Estimate sigma_1s_deg_per_rth;
  // B in deg/s: the Allan floor over 0.664 (flicker noise's sigma = B sqrt(2 ln 2 / pi)), at
  // the tau where the curve is lowest among the taus with ten clusters in the rest.
  Estimate bias_instability_dps;
  double bias_instability_tau_s = 0.0;
  // Whether the curve turns up after that point beyond its scatter. False: the curve is
  // still falling at the rest's end, the floor lies beyond it and bias_instability_dps is
  // only an upper bound.
  bool floor_reached = false;
  std::vector<core::AllanPoint> allan_dps;  // the curve, 10 cluster sizes a decade
};

// `V`: one gyro channel's samples over a rest, uniform at rate_Hz; `scale_V_per_dps` turns
// them into deg/s. Throws core::InputError for a rate or scale that is not finite and
// nonzero (the rate positive), a non-finite sample, a rest shorter than three clusters of
// 1 s, or one too short for four cluster sizes of ten clusters from the fit's shortest.
RestNoise rest_noise(const Eigen::Ref<const Eigen::VectorXd>& V, double rate_Hz,
                     double scale_V_per_dps);

}  // namespace gyrorig::calib
