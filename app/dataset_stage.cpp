#include "dataset_stage.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>

#include "commands.hpp"
#include "figures_dataset.hpp"
#include "gyrorig/core/version.hpp"
#include "gyrorig/io/manifest.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "gyrorig/io/sha256.hpp"
#include "progress.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

void print_summary(const dataset::DatasetSpec& spec, const dataset::BuildSummary& s,
                   Clock::time_point start, const fs::path& out, const std::string& what) {
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  fmt::print(
      "{}: {} trials{} ({} failed; train {}, val {}, test {}; {} kept from the journal, {} "
      "physics runs) in {:.1f} s ({:.2f} trials/s; trials {:.1f} s, writing {:.1f} s) -> {}\n",
      spec.name, s.trials, what, s.failed, s.per_split[0], s.per_split[1], s.per_split[2], s.kept,
      s.simulations, wall, static_cast<double>(s.trials) / wall, s.compute_s, s.write_s,
      out.string());
}

// A word the shell takes as it is: left bare when it is plain, else in single quotes.
std::string shell_word(const std::string& w) {
  const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("._+-", c) != nullptr;
  });
  if (plain) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The one command that makes the same files, however this run was split or resumed, run in
// the spec's folder: the spec by its file name and the output folder as DIR, so the
// datasheet's bytes depend on neither the working folder nor how either path was typed.
std::string rebuild_command(const std::string& spec_file, const DatasetCommandOptions& o,
                            bool compress) {
  return fmt::format("gyrorig dataset {} --out DIR --format {}{}",
                     shell_word(fs::path(spec_file).filename().string()), o.format_name,
                     compress ? "" : " --no-compress");
}

// The records of a shard are published as kShardRecords: a hard link to the journal, so the
// journal stays whole until the folder is published (a failed publish can still resume).
void stage_shard_records(const fs::path& journal, const fs::path& staging) {
  std::error_code ec;
  fs::create_hard_link(journal, staging / dataset::kShardRecords, ec);
  if (ec) fs::copy_file(journal, staging / dataset::kShardRecords, ec);
  if (ec) throw std::runtime_error("cannot stage " + journal.string() + ": " + ec.message());
}

void build_and_publish(const dataset::DatasetSpec& spec, const DatasetCommandOptions& o,
                       const sweep::MpiSession* mpi) {
  const auto start = Clock::now();
  io::OutputFolder out(o.out, "dataset", {"--out", {"*"}});
  out.add_input("dataset_sha256", dataset::dataset_identity(spec));
  dataset::BuildOptions b = o.build;
  b.journal = out.dir() / dataset::kDatasetJournal;
  b.mpi = mpi;
  b.command = rebuild_command(spec.file, o, b.compress);
  dataset::BuildSummary summary;
  {
    const std::size_t trials =
        b.shard ? (spec.trials + b.shard->n - b.shard->k) / b.shard->n : spec.trials;
    Progress progress("dataset " + spec.name, trials);
    b.progress = [&](std::size_t done) { progress.items_done(done); };
    summary = dataset::build_dataset(spec, out.staging(), b);
  }
  if (b.shard) stage_shard_records(b.journal, out.staging());
  if (!b.shard && o.figures) dataset_overview_figure(out.staging(), spec, summary.rows);
  out.publish();
  // Published: the journal is the dataset's second copy, no longer needed to resume.
  std::error_code ec;
  fs::remove(b.journal, ec);
  if (ec) {
    fmt::print(stderr, "gyrorig: warning: cannot remove the journal {}: {}\n", b.journal.string(),
               ec.message());
  }
  print_summary(spec, summary, start, o.out,
                b.shard ? fmt::format(" of shard {}/{}", b.shard->k, b.shard->n) : "");
}

}  // namespace

void run_dataset_command(const dataset::DatasetSpec& spec, const DatasetCommandOptions& o) {
  std::optional<sweep::MpiSession> mpi;
  if (o.mpi) mpi.emplace();
  if (mpi) {
    // Every rank reads the spec and scene from its own disk: a stale copy on one node would
    // make trials of another dataset. The ranks agree first, or all stop.
    const std::string mine = dataset::dataset_identity(spec) + " " + core::kVersion;
    if (sweep::mpi_broadcast(*mpi, mine) != mine) {
      fmt::print(stderr,
                 "gyrorig: rank {}: {} or its base scene differs from rank 0's (or the "
                 "gyrorig version): every rank must read the same files\n",
                 mpi->rank(), spec.file);
      mpi->abort(2);
    }
  }
  if (mpi && mpi->rank() != 0) {  // a worker: trials in, records out; rank 0 writes
    dataset::serve_dataset_trials(spec, *mpi, o.build.compress);
    return;
  }
  try {
    build_and_publish(spec, o, mpi ? &*mpi : nullptr);
  } catch (...) {
    // The workers wait for trials that will never come: end them with rank 0.
    if (mpi && mpi->size() > 1) {
      try {
        throw;
      } catch (const std::exception& e) {
        fmt::print(stderr, "gyrorig: dataset failed on rank 0: {}\n", e.what());
      }
      mpi->abort(2);
    }
    throw;
  }
}

namespace {

std::vector<dataset::RecordFileIndex> read_shards(const std::vector<fs::path>& dirs) {
  if (dirs.empty()) throw InputError("gyrorig dataset merge: give the shard folders to join");
  std::vector<dataset::RecordFileIndex> shards;
  std::vector<bool> seen;
  for (const auto& d : dirs) {
    io::require_complete_folder(d, "shard folder");
    const fs::path file = d / dataset::kShardRecords;
    auto s = dataset::scan_record_file(file, dataset::ScanMode::kPublished);
    if (!s) throw InputError(file.string() + ": not found (not a dataset shard folder)");
    if (s->header.shard.empty()) throw InputError(file.string() + ": not a shard's records");
    if (shards.empty()) {
      seen.assign(s->header.trials, false);
    } else if (s->header.gyrorig_version != shards.front().header.gyrorig_version ||
               s->header.dataset_sha256 != shards.front().header.dataset_sha256 ||
               s->header.trials != shards.front().header.trials ||
               s->header.compress != shards.front().header.compress) {
      throw InputError(file.string() +
                       ": a shard of another dataset (or gyrorig version, or --no-compress "
                       "setting) than " +
                       shards.front().path.string());
    }
    for (const auto& [id, at] : s->records) {
      if (seen[id])
        throw InputError(file.string() + ": trial " + std::to_string(id) + " is in two shards");
      seen[id] = true;
    }
    shards.push_back(std::move(*s));
  }
  const auto missing = std::count(seen.begin(), seen.end(), false);
  if (missing > 0) {
    const auto first = std::find(seen.begin(), seen.end(), false) - seen.begin();
    throw InputError(
        fmt::format("gyrorig dataset merge: {} of {} trials are in no shard (the "
                    "first: trial {}); run the missing shards first",
                    missing, seen.size(), first));
  }
  return shards;
}

}  // namespace

void merge_dataset_shards(const std::vector<fs::path>& shard_dirs,
                          const std::optional<std::string>& spec_file,
                          const DatasetCommandOptions& options) {
  const auto start = Clock::now();
  const auto shards = read_shards(shard_dirs);
  const auto& header = shards.front().header;
  if (header.gyrorig_version != core::kVersion) {
    throw InputError(shards.front().path.string() + ": made by gyrorig " + header.gyrorig_version +
                     ", not this " + core::kVersion +
                     ": merge with the version that made the shards");
  }
  const std::string file = spec_file.value_or(header.spec_file);
  const dataset::DatasetSpec spec = dataset::read_dataset_spec(file);
  if (dataset::dataset_identity(spec) != header.dataset_sha256 || spec.trials != header.trials) {
    throw InputError(file +
                     ": not the dataset the shards made (it or its base scene changed); give "
                     "the shards' spec with --spec");
  }
  io::OutputFolder out(options.out, "dataset", {"--out", {"*"}});
  out.add_input("dataset_sha256", header.dataset_sha256);
  dataset::BuildOptions b = options.build;
  b.compress = header.compress;  // the shards' chunks are what the file holds
  b.command = rebuild_command(file, options, b.compress);
  dataset::BuildSummary summary;
  {
    Progress progress("dataset merge " + spec.name, spec.trials);
    b.progress = [&](std::size_t done) { progress.items_done(done); };
    summary = dataset::merge_dataset(spec, shards, out.staging(), b);
  }
  if (options.figures) dataset_overview_figure(out.staging(), spec, summary.rows);
  out.publish();
  print_summary(spec, summary, start, options.out,
                fmt::format(" from {} shards", shard_dirs.size()));
}

}  // namespace gyrorig::app
