#pragma once
// A sweep's figures (PLplot PNG, the project's plotting): the scale error and the interval's
// width against each varied key, the interval's coverage per design point, a heat map of the
// objective over a two-key grid, and each point's swing envelope.
#include <filesystem>
#include <vector>

#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/sweep/results.hpp"

namespace gyrorig::app {

// Writes fig_sweep_error.png, fig_sweep_coverage.png, fig_sweep_envelope.png and, for a grid
// of exactly two numeric keys, fig_sweep_heatmap.png into dir; returns the files written.
std::vector<std::filesystem::path> write_sweep_figures(
    const std::filesystem::path& dir, const sweep::SweepPlan& plan,
    const std::vector<sweep::CaseResult>& cases, const std::vector<sweep::PointSummary>& ranked);

}  // namespace gyrorig::app
