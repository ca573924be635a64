#include "gyrorig/dataset/build.hpp"

#include <optional>

#include "csv_writer.hpp"
#include "datasheet.hpp"
#include "gyrorig/dataset/hdf5_writer.hpp"
#include "gyrorig/dataset/trials.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/sweep/parallel.hpp"

namespace gyrorig::dataset {

BuildSummary build_dataset(const DatasetSpec& spec, const std::filesystem::path& dir,
                           const BuildOptions& options) {
  io::ensure_directory(dir);
  const int threads = sweep::resolve_threads(options.threads, spec.trials);
  pipeline::PhysicsCache cache(4 * static_cast<std::size_t>(threads));
  std::optional<Hdf5Writer> h5;
  std::optional<CsvWriter> csv;
  if (options.format != Format::kCsv) {
    h5.emplace(dir / kDatasetH5, spec, Hdf5Options{options.compress});
  }
  if (options.format != Format::kHdf5) csv.emplace(dir / "csv", spec);
  BuildSummary summary;
  // A batch per round: every thread busy, and at most a few trials per thread held in memory
  // before the writer takes them in order.
  const std::size_t batch = 4 * static_cast<std::size_t>(threads);
  std::vector<TrialRecord> records;
  for (std::size_t first = 0; first < spec.trials; first += batch) {
    const std::size_t n = std::min(batch, spec.trials - first);
    records.assign(n, TrialRecord{});
    sweep::parallel_indexed(n, threads, [&](std::size_t k) {
      records[k] = run_dataset_trial(spec, first + k, &cache);
    });
    for (const auto& r : records) {
      if (h5) h5->add(r);
      if (csv) csv->add(r);
      ++summary.trials;
      if (r.status != "ok") ++summary.failed;
      ++summary.per_split[r.split == "train" ? 0 : r.split == "val" ? 1 : 2];
      if (options.progress) options.progress(summary.trials);
    }
  }
  if (h5) h5->finish();
  if (csv) csv->finish();
  summary.simulations = cache.simulations();
  io::write_file_atomic(dir / "DATASHEET.md", datasheet_md(spec, summary, options));
  return summary;
}

}  // namespace gyrorig::dataset
