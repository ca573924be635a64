#pragma once
#include <filesystem>

#include "gyrorig/sim/rig_constants.hpp"
#include "gyrorig/sim/truth_trace.hpp"

namespace gyrorig::app {

// dir/fig_model_vs_simbody.png: the pendulum angle from Simbody (nonlinear, every pivot loss)
// and from the paper's linear second-order model over the first swings after release, and
// their difference over the whole trial. Written under a temporary name, then renamed.
std::filesystem::path write_model_figure(const std::filesystem::path& dir,
                                         const sim::TruthTrace& trace,
                                         const sim::RigConstants& constants, double release_deg);

}  // namespace gyrorig::app
