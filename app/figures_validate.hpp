#pragma once
// The validation report's figure per case: each seed's Kc error with its 95 % interval, so a
// reader sees at a glance which seeds miss the truth and whether the intervals are too tight.
#include <filesystem>
#include <string>

#include "gyrorig/validate/run_suite.hpp"

namespace gyrorig::app {

// DIR/fig_case_NN.png (NN: the case's index from 1): least squares and the histogram mode
// (the paper's method) per seed, error relative to the truth in %, bars the 95 % intervals.
std::filesystem::path case_interval_figure(const std::filesystem::path& dir, std::size_t index,
                                           const validate::CaseOutcome& outcome,
                                           const std::string& channel);

}  // namespace gyrorig::app
