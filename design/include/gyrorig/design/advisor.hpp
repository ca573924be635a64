#pragma once
// `gyrorig design` in memory: the model's prediction searched by NLopt (search.hpp), the
// objective along each variable through the optimum and its slope there, and the best designs
// found confirmed by a Monte Carlo sweep on common seeds on the sweep engine, beside the base
// scene as written, so the report sets predicted against measured.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "gyrorig/design/design_file.hpp"
#include "gyrorig/design/model.hpp"
#include "gyrorig/design/pareto.hpp"
#include "gyrorig/design/search.hpp"
#include "gyrorig/sweep/engine.hpp"

namespace gyrorig::design {

// The least-squares Kc's error against the truth over a design's Monte Carlo seeds, %.
struct Measured {
  std::size_t seeds = 0, ok = 0;  // cases run, cases that calibrated
  double mean_err_pct = 0.0, sd_pct = 0.0, rms_pct = 0.0;
  std::vector<double> errors_pct;  // by seed; NaN where the case failed
};

struct Confirmation {
  std::size_t evaluation = 0;  // the prediction (Model::evaluations index)
  Measured measured;
  double predicted_sd_pct = 0.0;   // u_c
  double predicted_rms_pct = 0.0;  // sqrt(u_c^2 + bias^2)
  // u_c less the lines of what the scene holds at one value on every seed (fixed_lines()):
  // what a Monte Carlo of one rig can see as spread; the rest it sees in its mean error.
  double predicted_spread_pct = 0.0;
  // predicted / measured - 1: the target is |.| <= 0.2 at every confirmed design. Like with
  // like: the rms (bias and every line) and the spread (the seed's lines); u_c against the
  // sd only where the fixed lines are negligible (the pot's).
  double sd_deviation() const { return predicted_sd_pct / measured.sd_pct - 1.0; }
  double spread_deviation() const { return predicted_spread_pct / measured.sd_pct - 1.0; }
  double rms_deviation() const { return predicted_rms_pct / measured.rms_pct - 1.0; }
};

// The budget lines whose source the scene holds fixed: the encoder's eccentricity (its
// phase), the logger's clock (its drift), the output filter's gain and the delay's bound.
const std::vector<std::string>& fixed_lines();
// u_c of `b` without fixed_lines(), % of its Kc.
double seed_spread_pct(const calib::UncertaintyBudget& b);

struct Profile {
  std::size_t variable = 0;
  std::vector<std::size_t> evaluations;  // along the variable, lowest value first
};

struct DesignResult {
  DesignSpec spec;
  std::vector<Evaluation> evaluations;  // every prediction, in order (design.csv)
  SearchResult search;
  std::size_t optimum = 0;        // evaluation of the best feasible design
  std::vector<Profile> profiles;  // one per variable
  // d objective / d variable at the optimum (objective units per the key's unit), by central
  // differences of one step (a stepped variable's, a hundredth of a continuous one's range),
  // one-sided at a bound; NaN for a choice (its profile gives each) or where a neighbour
  // failed.
  std::vector<double> sensitivity;
  // With two objectives: the scans (pareto.hpp) and the front, the lowest first objective
  // first; the optimum is the front's first design, and the confirmed designs are spread
  // along it. search then sums the scans' evaluations.
  std::vector<FrontScan> scans;
  std::vector<std::size_t> front;
  std::vector<Confirmation> confirmed;  // the top designs, best predicted first
  Confirmation base;                    // the base scene as written
  std::size_t simulations = 0;          // rig designs simulated (predictions and Monte Carlo)
};

struct AdvisorOptions {
  int threads = 0;  // the Monte Carlo's (0: one per core); the search is serial
  std::function<void(const std::string& stage, std::size_t done, std::size_t total)> progress;
};

// Throws core::InputError when no design the search evaluated meets the constraints (naming
// the constraint most of them miss, with its file line) or every one failed.
DesignResult run_design(const DesignSpec& spec, const AdvisorOptions& options = {});

// The least-squares error over a finished sweep's cases of `channel`, against the pot or
// (`method` encoder.least_squares) the encoder.
Measured measured_errors(const std::vector<sweep::CaseResult>& cases, const std::string& channel,
                         const std::string& method = "least_squares");

}  // namespace gyrorig::design
