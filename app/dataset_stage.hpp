#pragma once
// `gyrorig dataset` after the spec is read: where the trials run (threads, or MPI ranks with
// rank 0 writing), the journal that lets a killed run resume, a shard's records, and the
// published folder; `gyrorig dataset merge` joins shard folders into what one run publishes.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/dataset/build.hpp"

namespace gyrorig::app {

struct DatasetCommandOptions {
  std::filesystem::path out;
  dataset::BuildOptions build;  // threads, format, compress, resume, shard
  std::string format_name;      // as --format says it (for the datasheet's rebuild command)
  bool mpi = false;
  bool figures = true;  // DIR/overview.png
};

void run_dataset_command(const dataset::DatasetSpec& spec, const DatasetCommandOptions& options);

// The shard folders' records (checked: one dataset, each trial once, every trial present)
// written as the whole dataset. `spec_file` overrides the path the shards recorded.
void merge_dataset_shards(const std::vector<std::filesystem::path>& shard_dirs,
                          const std::optional<std::string>& spec_file,
                          const DatasetCommandOptions& options);

}  // namespace gyrorig::app
