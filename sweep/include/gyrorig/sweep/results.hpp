#pragma once
// The text of a sweep's files, as pure functions (writing them is the caller's): results.csv,
// one row per case; summary.csv, one row per design point over its seeds, ranked by the
// objective; sensitivity.csv for sobol and morris samples; the ranked table the command
// prints. Numbers are written shortest round-trip (number_text.hpp), so equal results give
// equal bytes; a value that does not exist (a failed case) is an empty cell.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/sweep/ranking.hpp"

namespace gyrorig::sweep {

// A case's metrics in metric_columns(channels, encoder) order (kNoValue where absent: not ok,
// a channel the case did not calibrate, or no encoder in its recording). covers is 1 or 0.
std::vector<double> case_metrics(const CaseResult& c, const std::vector<std::string>& channels,
                                 bool encoder = false);

// The channel's method named by a method_keys() name (encoder.<method>: against the encoder);
// nullptr when the case has none.
const pipeline::MethodComparison* find_method(const pipeline::ChannelComparison* channel,
                                              const std::string& key);

// results.csv: case,point,seed, one column per varied key (its path), the metrics, status,
// reason.
std::vector<std::string> results_header(const SweepPlan& plan);
std::string results_csv(const SweepPlan& plan, const std::vector<CaseResult>& cases);

// How a point's seeds rank it: the mean over its ok cases of the objective column, of its
// magnitude for an error column (*_err_pct, *_err_mV), whose sign says only the direction.
bool ranks_by_magnitude(const std::string& column);

struct PointSummary {
  std::size_t point = 0;
  std::size_t rank = 0;  // 1 is the best; points without a value rank last, in point order
  std::size_t ok = 0, failed = 0;
  double objective = kNoValue;
  std::vector<double> objective_by_seed;  // the value ranked, by seed index; kNoValue: not ok
  Interval95 objective_ci95;              // of `objective` over the ok seeds
  // This point's objective less the best point's with its interval (ranking.hpp): paired per
  // seed with common seeds, Welch's otherwise. The best point's is 0 with no interval.
  Interval95 diff_to_best;
  std::vector<double> stats;  // in summary_stat_columns order
  // Not the best, and the interval of its difference to the best holds 0.
  bool indistinguishable_from_best() const { return rank > 1 && diff_to_best.holds_zero(); }
};

// Per channel and method: abs_scale_err_pct_{mean,sd,p95}, scale_err_pct_mean,
// ci95_width_pct_mean, coverage (the share of ok seeds whose interval holds the truth).
std::vector<std::string> summary_stat_columns(const std::vector<std::string>& channels,
                                              bool encoder = false);

// One summary per point, best first. `cases` by case index (SweepRun::cases).
std::vector<PointSummary> summarize(const SweepPlan& plan, const std::vector<CaseResult>& cases);

// summary.csv: rank, point, the varied keys, cases_ok, cases_failed, the objective as
// "mean(<column>)" or "mean_abs(<column>)", objective_ci95_lo, objective_ci95_hi,
// diff_to_best, diff_to_best_ci95_lo, diff_to_best_ci95_hi, indistinguishable_from_best (1 or
// 0; empty for the best and where there is no interval), then the stats.
std::string summary_csv(const SweepPlan& plan, const std::vector<PointSummary>& ranked);

// The ranked table for a terminal (the first max_rows points) and the best point's line.
std::string ranked_table(const SweepPlan& plan, const std::vector<PointSummary>& ranked,
                         std::size_t max_rows);
// `shown` writes a design value (the report shortens long numbers; by default exact, so the
// terminal's line can be set again).
std::string best_point(const SweepPlan& plan, const std::vector<PointSummary>& ranked,
                       const std::function<std::string(const std::string&)>& shown = {});

// sensitivity.csv for a sobol or morris sample ("" for the others): per grid combination and
// sampled parameter, the indices of the objective (each sample row's value is its point's
// objective over the seeds). Sobol: S1, S1_lo, S1_hi, ST, ST_lo, ST_hi (bootstrap 95 %, 1000
// replicates from sample.seed); Morris: mu, mu_star, sigma, effects.
std::string sensitivity_csv(const SweepPlan& plan, const std::vector<PointSummary>& ranked);

// One CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s);

}  // namespace gyrorig::sweep
