#pragma once
// A campaign's figures (PLplot, as app/plot.hpp draws them): per gyro calibrated on the table,
// its output against the rate along its own axis, one colour per mounting, with the combined
// line, and below it the steps' residuals in ppm of full scale; per gyro measured by whole
// turns, its position scale trial by trial against the combined one and the as-built one.
#include <filesystem>
#include <vector>

#include "gyrorig/campaign/combine.hpp"

namespace gyrorig::app {

// Writes campaign_<channel>.png into dir for every gyro with own-axis rate-step sessions and
// campaign_<channel>_position.png for every gyro with position-mode ones; returns the files
// written (each renamed into place when complete).
std::vector<std::filesystem::path> write_campaign_figures(
    const std::filesystem::path& dir, const campaign::CampaignSpec& spec,
    const campaign::CampaignFigures& figures, const std::vector<campaign::TrialOutcome>& outcomes);

}  // namespace gyrorig::app
