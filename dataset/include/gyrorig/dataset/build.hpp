#pragma once
// A whole dataset into a folder: trials computed on threads (sweep/parallel.hpp) in batches,
// and handed to one writer in id order, so the files do not depend on the thread count.
// Writes dataset.h5 and/or csv/ (folders of CSV and csv/manifest.csv), and DATASHEET.md.
// Nothing here publishes: the command stages into an io::OutputFolder.
#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "gyrorig/dataset/spec.hpp"

namespace gyrorig::dataset {

enum class Format { kHdf5, kCsv, kBoth };

struct BuildOptions {
  int threads = 0;  // 0: one per core
  Format format = Format::kHdf5;
  bool compress = true;
  std::function<void(std::size_t done)> progress;  // after each trial written
  std::string command;  // the command line that rebuilds it (for the datasheet)
};

struct BuildSummary {
  std::size_t trials = 0, failed = 0;
  std::array<std::size_t, 3> per_split{0, 0, 0};  // train, val, test
  std::size_t simulations = 0;                    // physics runs (distinct rig designs)
  // Wall time in the trials (on the threads) and in the writers (one thread, in id order),
  // so the writer's share of the run is measured, not guessed.
  double compute_s = 0.0, write_s = 0.0;
};

BuildSummary build_dataset(const DatasetSpec& spec, const std::filesystem::path& dir,
                           const BuildOptions& options);

}  // namespace gyrorig::dataset
