#pragma once
// A campaign's figures per gyro axis, per session and over the campaign (docs/campaigns.md).
// The table: the sessions whose mounting puts the gyro's own axis along the table's give its
// line scale and bias (weighted over repeats and both signs of mounting), its nonlinearity and
// its repeatability; every other table session gives its cross-axis slope, the input of the
// misalignment matrix; a position-mode session gives its own-axis gyro's position scale only
// (none of the rate-step figures). The pendulum: each session's Kc per method, and combined.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "gyrorig/campaign/misalignment_figures.hpp"
#include "gyrorig/campaign/run_campaign.hpp"

namespace gyrorig::campaign {

// A weighted mean of estimates and its standard error (the table's trials weighted by their
// session's pooled fit error, combine.cpp says why): the larger of the fits' (1/sqrt(sum w),
// w = 1/se^2) and the spread's (the weighted scatter about the mean, n - 1 degrees of freedom),
// so neither repeats that scatter more than their fits say nor a single fit is trusted beyond
// what it shows. Expanded by k = 2 where the fits' error is the larger, else by Student's t
// for 95.45 % (the level k = 2 gives a normal, JCGM 100 annex G) with the spread's n - 1
// degrees of freedom: six trials' spread held the truth at k = 2 on 0.90 of 50 seeds (the
// zero-rate scale), as t with 5 dof predicts (0.898), since a spread of a few values is
// itself uncertain.
// The coverage factor at 95.45 % for a standard error of `dof` degrees of freedom: 2 when
// infinite (the normal's), else Student's t (JCGM 100 annex G).
double coverage_factor_for(double dof);

struct Combined {
  double value = 0.0;
  double std_error_fit = 0.0;
  double std_error_spread = 0.0;  // 0 with one estimate
  std::size_t count = 0;
  double std_error() const { return std::max(std_error_fit, std_error_spread); }
  // The spread's n - 1 where it rules, else infinite (the fits' error taken as known).
  double dof() const;
  double coverage_factor() const;
  double expanded() const { return coverage_factor() * std_error(); }
};

// Throws std::invalid_argument for no values, sizes that differ, or a standard error not
// above zero or not finite.
Combined combine(const std::vector<double>& values, const std::vector<double>& std_errors);

// The sample standard deviation of `values` (0 below two) and its degrees of freedom.
struct Spread {
  double std = 0.0;
  std::size_t dof = 0;
};
Spread spread(const std::vector<double>& values);

struct TableFigures {  // one gyro, over a set of own-axis trials
  std::vector<std::size_t> trials;
  Combined scale_V_per_dps, bias_V;
  // The line's largest residual, each trial's, their mean: a diagnostic only, since the
  // noise biases it up (docs/reliability.md); the nonlinearity is the polynomial's.
  Combined max_residual_ppm_fs;
  Spread repeat_V_per_dps;  // pooled over sessions: scale's 1 sigma over repeats
  double repeatability_ppm() const;
  double truth_scale_V_per_dps = 0.0, truth_zero_rate_V = 0.0;
  // trial_figures.hpp's, weighted as the scale is; count 0 when the trials have none.
  Combined zero_rate_scale_V_per_dps, nonlinearity_ppm_fs, asymmetry_ppm;
  double truth_zero_rate_scale_V_per_dps = 0.0, truth_nonlinearity_ppm_fs = 0.0,
         truth_asymmetry_ppm = 0.0;  // rate_figures_truth's, the trials' mean
  // The rests' noise, each trial's weighted by its own interval; count 0 when a trial has none.
  Combined angle_random_walk_deg_per_rth, bias_instability_dps;
  std::size_t bias_floors_reached = 0;  // of the trials' rests
  double truth_angle_random_walk_deg_per_rth = 0.0, truth_bias_instability_dps = 0.0;
  // What the logger records of the white noise (pipeline/rate_figures_truth.hpp).
  double truth_angle_random_walk_as_logged_deg_per_rth = 0.0;
};

struct CrossAxis {  // one gyro in one session that turns the board about another axis
  std::size_t session = 0;
  // The output's slope per °/s of table rate along the board's own +axis (the mounting's
  // sign taken out), and the same as a fraction of the gyro's scale.
  Combined slope_V_per_dps;
  Combined bias_V;  // the output at zero table rate: the g-sensitivity's input
  double truth_slope_V_per_dps = 0.0;
};

struct GyroFigures {
  std::string channel;
  int axis = 0;
  std::vector<std::size_t> own_sessions;
  std::vector<TableFigures> per_session;  // one per own session, in the same order
  TableFigures combined;                  // over every own session (empty trials: none)
  std::vector<CrossAxis> cross_axis;
  // The position method's scale (position-mode sessions along the gyro's axis), in the board's
  // own +axis sign, weighted over its trials as the line's scale is; count 0 without such a
  // session. The truth: the trials' mean of TurnGyroFit's.
  std::vector<std::size_t> position_sessions;
  Combined position_scale_V_per_dps;
  double truth_position_scale_V_per_dps = 0.0;
};

struct PendulumMethod {  // one channel's Kc by one method
  std::string channel, method;
  std::vector<std::size_t> sessions;
  std::vector<Combined> per_session;
  Combined combined;
  double truth_scale_V_per_dps = 0.0;  // the trials' mean
};

struct CampaignFigures {
  std::vector<GyroFigures> table;  // every logged gyro of the table sessions
  std::vector<PendulumMethod> pendulum;
  MisalignmentFigures misalignment;  // over the table sessions
};

CampaignFigures combine_campaign(const CampaignSpec& spec,
                                 const std::vector<TrialOutcome>& outcomes);

}  // namespace gyrorig::campaign
