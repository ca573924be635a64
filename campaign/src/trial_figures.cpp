#include "gyrorig/campaign/trial_figures.hpp"

#include <cmath>

#include "gyrorig/calib/rate_figures.hpp"
#include "gyrorig/calib/rest_noise.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::campaign {

OwnAxisFigures own_axis_figures(const calib::RateStepFit& fit, int sign) {
  std::vector<calib::RateStepMean> own = fit.steps;
  for (auto& m : own) m.rate_dps *= sign;
  // The line's scatter is measured about a cubic (rate_steps.hpp), so it is the random part
  // alone and its degrees of freedom are the scale's.
  const double dof = fit.scale_V_per_dps.dof;
  const calib::RatePolynomial p =
      calib::fit_rate_polynomial(own, kCampaignPolynomialDegree, fit.random_std_V, dof);
  OwnAxisFigures f;
  f.zero_rate_scale_V_per_dps = p.zero_rate_scale_V_per_dps;
  f.nonlinearity_ppm_fs = calib::nonlinearity(p).ppm_fs;
  f.polynomial = p;
  f.asymmetry_ppm = calib::scale_asymmetry(own, fit.random_std_V, dof).ppm;
  return f;
}

void add_rest_noise(OwnAxisFigures& f, const Eigen::VectorXd& t_s, const Eigen::VectorXd& V,
                    double rest_end_s) {
  Eigen::Index n = 0;
  while (n < t_s.size() && t_s(n) < rest_end_s) ++n;
  if (n < 3) return;
  const double rate_Hz = static_cast<double>(n - 1) / (t_s(n - 1) - t_s(0));
  try {
    const calib::RestNoise r =
        calib::rest_noise(V.head(n), rate_Hz, std::abs(f.zero_rate_scale_V_per_dps.value));
    f.angle_random_walk_deg_per_rth = r.angle_random_walk_deg_per_rth;
    f.bias_instability_dps = r.bias_instability_dps;
    f.bias_floor_reached = r.floor_reached;
  } catch (const core::InputError&) {
    // A rest shorter than three 1 s clusters, or too short for the white term's fit, gives no
    // Allan figure: the noise stays unset.
  }
}

}  // namespace gyrorig::campaign
