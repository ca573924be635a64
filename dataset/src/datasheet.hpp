#pragma once
// DIR/DATASHEET.md (after Gebru et al.'s "Datasheets for Datasets"): what the dataset is for,
// how it was made, every field with its unit, every distribution, the counts per split, the
// seed and the command that rebuilds it, and what the sensor model leaves out.
#include <string>

#include "gyrorig/dataset/build.hpp"

namespace gyrorig::dataset {

std::string datasheet_md(const DatasetSpec& spec, const BuildSummary& summary,
                         const BuildOptions& options);

// A distribution as the datasheet states it: "uniform [a, b)", "one of: 0.1, 0.2", ...
std::string describe(const sweep::Distribution& d);

}  // namespace gyrorig::dataset
