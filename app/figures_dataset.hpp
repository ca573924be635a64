#pragma once
// The dataset's overview figure: what was drawn and what the pipeline's calibration made of
// it, so a reader sees the spread of the trials before opening dataset.h5.
#include <filesystem>
#include <vector>

#include "gyrorig/dataset/build.hpp"

namespace gyrorig::app {

// DIR/overview.png: a histogram of each numeric drawn parameter (the first three) and of the
// least-squares Kc error of the first calibrated gyro, over the trials that ran ("ok").
std::filesystem::path dataset_overview_figure(const std::filesystem::path& dir,
                                              const dataset::DatasetSpec& spec,
                                              const std::vector<dataset::TrialRow>& rows);

}  // namespace gyrorig::app
