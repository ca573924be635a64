#pragma once
// `gyrorig design`'s figure: the predicted objective along each variable through the optimum
// (the profile), the optimum marked, infeasible designs apart from feasible ones.
#include <filesystem>

#include "gyrorig/design/advisor.hpp"

namespace gyrorig::app {

// DIR/fig_design_profiles.png; returns its path.
std::filesystem::path design_profiles_figure(const std::filesystem::path& dir,
                                             const design::DesignResult& r);

}  // namespace gyrorig::app
