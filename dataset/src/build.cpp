#include "gyrorig/dataset/build.hpp"

#include <chrono>
#include <future>
#include <optional>
#include <stdexcept>

#include <H5Cpp.h>

#include "csv_writer.hpp"
#include "datasheet.hpp"
#include "gyrorig/dataset/hdf5_writer.hpp"
#include "gyrorig/dataset/trials.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/sweep/parallel.hpp"

namespace gyrorig::dataset {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Writers {
  std::optional<Hdf5Writer> h5;
  std::optional<CsvWriter> csv;
};

void write_batch(Writers& w, const std::vector<TrialRecord>& records, BuildSummary& summary,
                 const BuildOptions& options) {
  for (const auto& r : records) {
    if (w.h5) w.h5->add(r);
    if (w.csv) w.csv->add(r);
    ++summary.trials;
    if (r.status != "ok") ++summary.failed;
    ++summary.per_split[r.split == "train" ? 0 : r.split == "val" ? 1 : 2];
    if (options.progress) options.progress(summary.trials);
  }
}

BuildSummary build_dataset_files(const DatasetSpec& spec, const std::filesystem::path& dir,
                                 const BuildOptions& options) {
  io::ensure_directory(dir);
  const int threads = sweep::resolve_threads(options.threads, spec.trials);
  pipeline::PhysicsCache cache(4 * static_cast<std::size_t>(threads));
  Writers w;
  if (options.format != Format::kCsv) {
    w.h5.emplace(dir / kDatasetH5, spec, Hdf5Options{options.compress});
  }
  if (options.format != Format::kHdf5) w.csv.emplace(dir / "csv", spec);
  BuildSummary summary;
  // A batch: a few trials per thread, held in memory until the writer takes them in id order.
  const std::size_t batch = 4 * static_cast<std::size_t>(threads);
  const auto compute = [&](std::size_t first) {
    const auto t0 = Clock::now();
    std::vector<TrialRecord> records(std::min(batch, spec.trials - first));
    sweep::parallel_indexed(records.size(), threads, [&](std::size_t k) {
      records[k] = run_dataset_trial(spec, first + k, &cache);
    });
    summary.compute_s += seconds_since(t0);
    return records;
  };
  // The writer works on one batch while the threads compute the next, so the file's single
  // writer costs little wall time; the order of the trials in the file stays the ids'.
  std::vector<TrialRecord> current = compute(0);
  for (std::size_t first = 0; first < spec.trials; first += batch) {
    std::future<std::vector<TrialRecord>> next;
    if (first + batch < spec.trials) next = std::async(std::launch::async, compute, first + batch);
    const auto t0 = Clock::now();
    write_batch(w, current, summary, options);
    summary.write_s += seconds_since(t0);
    current = next.valid() ? next.get() : std::vector<TrialRecord>{};
  }
  const auto t0 = Clock::now();
  if (w.h5) w.h5->finish();
  if (w.csv) w.csv->finish();
  summary.write_s += seconds_since(t0);
  summary.simulations = cache.simulations();
  io::write_file_atomic(dir / "DATASHEET.md", datasheet_md(spec, summary, options));
  return summary;
}

}  // namespace

BuildSummary build_dataset(const DatasetSpec& spec, const std::filesystem::path& dir,
                           const BuildOptions& options) {
  // HDF5's C++ exceptions are not std::exceptions: the command would end in std::terminate
  // on a full disk. They become runtime_errors (exit status 1) with HDF5's own message, and
  // HDF5's automatic error stack print is off.
  H5::Exception::dontPrint();
  try {
    return build_dataset_files(spec, dir, options);
  } catch (const H5::Exception& e) {
    throw std::runtime_error("writing " + (dir / kDatasetH5).string() + ": " + e.getFuncName() +
                             ": " + e.getDetailMsg());
  }
}

}  // namespace gyrorig::dataset
