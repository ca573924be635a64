#pragma once
// The GUM uncertainty budget of the least-squares Kc (JCGM 100:2008): each source an input
// quantity x_i with its standard uncertainty u(x_i), its sensitivity c_i = dKc/dx_i and its
// degrees of freedom; the combined standard uncertainty u_c = sqrt(sum (c_i u(x_i))^2), the
// effective degrees of freedom by Welch-Satterthwaite and the expanded uncertainty
// U = t95(nu_eff) u_c. The bootstrap interval calibration.json reports stays what it was; the
// budget says which source limits it and adds the ones a resampling of one recording cannot
// see (the clock, the encoder's eccentricity, the delay). docs/calibrate.md, "Uncertainty
// budget", derives each line and checks it by Monte Carlo (JCGM 101).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/scale_correction.hpp"

namespace gyrorig::calib {

struct BudgetLine {
  std::string source;        // e.g. "gyro_noise"
  std::string type;          // "A" (from the recording's scatter) or "B" (from a stated bound)
  std::string distribution;  // "normal", "rectangular", "arcsine" or "none" (no contribution)
  double standard_uncertainty = 0.0;    // u(x_i), in `unit`
  std::string unit;                     // of x_i
  double sensitivity = 0.0;             // c_i: V/(deg/s) per `unit`
  double contribution_V_per_dps = 0.0;  // |c_i| u(x_i)
  double dof = 0.0;                     // infinite for a Type B bound
  std::string note;  // where u(x_i) comes from, "assumed" where no source gives it
};

struct UncertaintyBudget {
  double kc_V_per_dps = 0.0;  // the least-squares Kc the budget is of
  std::vector<BudgetLine> lines;
  double combined_V_per_dps = 0.0;  // u_c
  double dof_effective = 0.0;       // Welch-Satterthwaite
  double coverage_factor = 0.0;     // t95(dof_effective)
  double expanded_V_per_dps = 0.0;  // U = k u_c
  std::string dominant;             // the source of the largest contribution
};

// What the budget is made of, all from the recording and the calibration's own fits.
struct BudgetInput {
  double kc_V_per_dps = 0.0;  // the reported least-squares Kc (corrected), nonzero
  // The swing the line was fitted to: sum (omega - mean)^2 and sum alpha^2 (alpha the filtered
  // reference rate's derivative), over its samples.
  double s_omega_dps2 = 0.0;
  double s_alpha_dps2_per_s2 = 0.0;
  double swing_frequency_Hz = 0.0;  // 1 / damped period
  double sample_rate_Hz = 0.0;
  // At rest, raw (unfiltered) pooled scatter and its ADC step: the gyro in V, the reference's
  // angle in degrees; the degrees of freedom of each scatter.
  double gyro_rest_variance_V2 = 0.0, gyro_lsb_V = 0.0, gyro_rest_dof = 0.0;
  double angle_rest_variance_deg2 = 0.0, angle_lsb_deg = 0.0, angle_rest_dof = 0.0;
  // The least-squares bootstrap's relative variance of Kc with the reference's slope draw
  // taken out (what resampling the swing saw), and its degrees of freedom.
  double swing_bootstrap_rel_variance = 0.0, swing_bootstrap_dof = 0.0;
  // The reference's scale: relative standard uncertainty and dof (a static table's points
  // less its coefficients), and where it comes from; 0 and exact for an encoder.
  double reference_scale_rel_std = 0.0, reference_scale_dof = 0.0;
  std::string reference_scale_note;
  bool reference_is_encoder = false;
  std::optional<double> eccentricity_arcsec;  // the encoder's stated once-per-turn error
  ScaleCorrection output_filter;              // the gain correction to DC
  ScaleCorrection bend;                       // applied when bend_applied
  bool bend_applied = false;
  // With the bend applied Kc is b of V = a + b omega + c omega^3, and the white noise reaches
  // it twice: through the line and through c times the line's beta (the slope of omega^3 on
  // omega). SwingMoments' cubic sums; 0: the line's sensitivities.
  double beta_dps2 = 0.0, s_cubic_resid_dps6 = 0.0, s_cubic_rate_dps6_per_s2 = 0.0,
         s_alpha_cubic_rate_dps4_per_s2 = 0.0;
  double bend_shift_pct = 0.0;  // the line's slope above the scale at zero rate
  double clock_tolerance_ppm = 0.0;
  // The times corrected against an outside clock (CalibrationInput::clock_fit_rel_std): the
  // tolerance above is then that clock's, and the rate fit's own uncertainty a Type A line.
  std::optional<double> clock_fit_rel_std;
  double clock_fit_dof = 0.0;
};

// Throws core::InputError for a zero or non-finite Kc, a swing without spread, or a negative
// variance or tolerance.
UncertaintyBudget uncertainty_budget(const BudgetInput& input);

// sum (omega - mean)^2 and sum (d omega / dt)^2 (central differences, one-sided at the ends)
// over a swing sampled at fs_Hz; beta the slope of omega^3 on omega, r = omega^3 less its line
// on omega (orthogonal to it), sum r^2, sum (dr/dt)^2 and sum alpha dr/dt.
struct SwingMoments {
  double s_omega_dps2 = 0.0, s_alpha_dps2_per_s2 = 0.0;
  double beta_dps2 = 0.0, s_cubic_resid_dps6 = 0.0, s_cubic_rate_dps6_per_s2 = 0.0,
         s_alpha_cubic_rate_dps4_per_s2 = 0.0;
};
SwingMoments swing_moments(const Eigen::Ref<const Eigen::VectorXd>& omega_dps, double fs_Hz);

}  // namespace gyrorig::calib
