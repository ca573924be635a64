#pragma once
// `gyrorig design`'s figure: the predicted objective along each variable through the optimum
// (the profile), the optimum marked, infeasible designs apart from feasible ones.
#include <filesystem>
#include <vector>

#include "gyrorig/design/advisor.hpp"

namespace gyrorig::app {

// DIR/fig_design_pareto.png with two objectives: every evaluation's pair as a dot, the front as
// a line through its points, the confirmed designs ringed; returns its path.
std::filesystem::path design_pareto_figure(const std::filesystem::path& dir,
                                           const design::DesignResult& r);

// The predicted objective along each variable through the optimum, four variables to a page:
// DIR/fig_design_profiles.png (the first four), fig_design_profiles_2.png (the next four), ...;
// returns their paths.
std::vector<std::filesystem::path> design_profiles_figures(const std::filesystem::path& dir,
                                                           const design::DesignResult& r);

}  // namespace gyrorig::app
