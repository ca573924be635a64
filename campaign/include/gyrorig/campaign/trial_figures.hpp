#pragma once
// One own-axis trial's figures of merit beyond the line (calib/rate_figures.hpp), in the
// gyro's own rate sign so that a mounting down the table's axis gives the same figures as
// one up it: the cubic's zero-rate scale c1, the nonlinearity and the asymmetry, each from
// the step means and the line fit's random scatter with its degrees of freedom.
#include <Eigen/Core>
#include <optional>

#include "gyrorig/calib/estimate.hpp"
#include "gyrorig/calib/rate_figures.hpp"
#include "gyrorig/calib/rate_steps.hpp"

namespace gyrorig::campaign {

inline constexpr int kCampaignPolynomialDegree = 3;

struct OwnAxisFigures {
  calib::Estimate zero_rate_scale_V_per_dps;
  calib::Estimate nonlinearity_ppm_fs;
  // The cubic the two above come from, in the gyro's own rate sign: trials are combined in
  // its coefficients before the nonlinearity is taken (combine.hpp), as the largest |deviation|
  // folds each trial's noise into a bias that a mean of trials' figures keeps whole.
  calib::RatePolynomial polynomial;
  calib::Estimate asymmetry_ppm;
  // From the trial's first rest (the table still before its first ramp; calib/rest_noise.hpp):
  // none when the rest is too short for three clusters of 1 s or for the white term's fit
  // beside the floor. The floor is an upper bound unless the Allan curve turned up inside the
  // rest.
  std::optional<calib::Estimate> angle_random_walk_deg_per_rth, bias_instability_dps;
  bool bias_floor_reached = false;
};

// `sign`: the mounting's (+1 up the table's axis, -1 down it). Throws core::InputError when
// the steps cannot give the figures (too few distinct rates, or on one side).
OwnAxisFigures own_axis_figures(const calib::RateStepFit& fit, int sign);

// Adds the noise of the samples of `V` (uniform times `t_s`) before `rest_end_s`, in deg/s
// through the zero-rate scale; leaves it unset for a rest rest_noise refuses (fewer than three
// 1 s clusters, or too few cluster sizes for the white term's fit).
void add_rest_noise(OwnAxisFigures& f, const Eigen::VectorXd& t_s, const Eigen::VectorXd& V,
                    double rest_end_s);

}  // namespace gyrorig::campaign
