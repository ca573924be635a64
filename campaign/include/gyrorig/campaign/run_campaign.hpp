#pragma once
// A campaign's trials: each (session, repeat, release) one trial with its seeds from
// batch/case_seeds.hpp by its index, run in memory on batch/'s thread pool. A rate-table
// trial is physics, sensors, the lab's recording and pipeline::calibrate_rate_table of every
// logged gyro; a pendulum trial is pipeline::run_trial with the default calibration. Each
// keeps its fits and its truth. The outcomes do not depend on the thread count.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/batch/case_seeds.hpp"
#include "gyrorig/calib/rate_steps.hpp"
#include "gyrorig/campaign/campaign_file.hpp"
#include "gyrorig/campaign/trial_figures.hpp"
#include "gyrorig/pipeline/rate_figures_truth.hpp"
#include "gyrorig/pipeline/trial.hpp"

namespace gyrorig::campaign {

struct TrialId {
  std::size_t index = 0;  // in the campaign: the sessions' trials in order
  std::size_t session = 0, repeat = 0, release = 0;
};

// Every trial of the campaign, in index order.
std::vector<TrialId> campaign_trials(const CampaignSpec& spec);

// One gyro on the table: its line against the table's commanded rate and what a perfect
// calibration would find.
struct TableGyroFit {
  std::string channel;  // e.g. idg300_gyro_y
  int axis = 0;         // the board axis it senses (0 x, 1 y, 2 z)
  calib::RateStepFit fit;
  // truth.json's rate_table line scale: the as-built transfer's line over the steps when the
  // gyro's axis is along the table's, else its sensitivity to the table's rate.
  double truth_line_scale_V_per_dps = 0.0;
  double truth_zero_rate_V = 0.0;  // the output at rest
  // With the gyro's axis along the table's: its figures beyond the line, and their as-built
  // truth at the run's temperature with the board's arm from the table's axis.
  std::optional<OwnAxisFigures> figures;
  std::optional<pipeline::RateFiguresTruth> truth_figures;
  // Every gyro: its sensing direction (T's row) and g-sensitivity as built.
  pipeline::RateFiguresTruth truth_axis;
};

// The gyro along the table's axis in a position-mode trial: the integral over whole turns
// against 360 N (calib::fit_turns, as `calibrate` of such a recording fits it). The other
// gyros are not fitted: the misalignment matrix is made from the rate-step lines with their
// zero-rate outputs per mounting, and a slope by another method is kept out of it.
struct TurnGyroFit {
  std::string channel;
  int axis = 0;
  calib::TurnsFit fit;  // against the table's angle
  // The scale in the board's own +axis sign (the mounting's taken out) and what the method
  // finds on the as-built transfer without noise (pipeline::position_scale_truth_V_per_dps).
  double own_scale_V_per_dps = 0.0;
  double truth_position_scale_V_per_dps = 0.0;
};

struct TrialOutcome {
  TrialId id;
  batch::CaseSeeds seeds;
  std::vector<TableGyroFit> table;                    // a rate-table trial in rate mode
  std::optional<TurnGyroFit> turns;                   // a rate-table trial in position mode
  std::optional<pipeline::TruthComparison> pendulum;  // a pendulum trial
};

struct RunOptions {
  int threads = 0;                           // 0: one per core
  std::function<void(std::size_t)> on_done;  // trials finished so far (any thread)
};

// Runs every trial. Throws core::InputError, naming the session, for a trial the recording
// cannot calibrate.
std::vector<TrialOutcome> run_campaign(const CampaignSpec& spec, const RunOptions& options = {});

// One trial alone (the thread pool's item).
TrialOutcome run_campaign_trial(const CampaignSpec& spec, const TrialId& id);

}  // namespace gyrorig::campaign
