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
  // predicted / measured - 1: the target is |.| <= 0.2 at every confirmed design.
  double sd_deviation() const { return predicted_sd_pct / measured.sd_pct - 1.0; }
  double rms_deviation() const { return predicted_rms_pct / measured.rms_pct - 1.0; }
};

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

// The least-squares error over a finished sweep's cases of `channel`.
Measured measured_errors(const std::vector<sweep::CaseResult>& cases, const std::string& channel);

}  // namespace gyrorig::design
