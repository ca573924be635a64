#pragma once
// DIR/report.html of a sweep: the ranked design table, the figures, and a rendered frame of
// the rig at the best and at the worst design point (so a reader sees the dead weight),
// self-contained (io/html_report.hpp).
#include <filesystem>
#include <vector>

#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/sweep/results.hpp"

namespace gyrorig::app {

// Writes the sweep figures (figures_sweep.hpp) and report.html into dir. Without OpenGL the
// frames are left out and the report says why.
void write_sweep_report(const std::filesystem::path& dir, const sweep::SweepPlan& plan,
                        const std::vector<sweep::CaseResult>& cases,
                        const std::vector<sweep::PointSummary>& ranked);

}  // namespace gyrorig::app
