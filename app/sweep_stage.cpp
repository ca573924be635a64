#include "sweep_stage.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <map>

#include "commands.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "gyrorig/sweep/case_journal.hpp"
#include "gyrorig/sweep/mpi_farm.hpp"
#include "gyrorig/sweep/results.hpp"
#include "progress.hpp"
#include "sweep_cases.hpp"
#include "sweep_report.hpp"
#include "sweep_shards.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;

namespace {

sweep::JournalHeader header_of(const sweep::SweepPlan& plan, const SweepCommandOptions& o) {
  sweep::JournalHeader h;
  h.sweep_sha256 = sweep::sweep_identity(plan);
  h.sweep_file = fs::absolute(plan.spec().file).lexically_normal().string();
  h.cases = plan.cases();
  if (o.shard) h.shard = std::to_string(o.shard->k) + "/" + std::to_string(o.shard->n);
  return h;
}

// What the journal of an interrupted run already holds, if resuming.
std::map<std::size_t, sweep::CaseResult> finished_cases(const fs::path& journal,
                                                        const sweep::JournalHeader& header,
                                                        const sweep::SweepPlan& plan,
                                                        const SweepCommandOptions& o) {
  if (!o.resume) return {};
  auto j = sweep::read_case_journal(journal, sweep::JournalRead::kResume);
  if (!j) {
    throw InputError("--resume: " + o.out.string() +
                     " holds no journal of an earlier run of this sweep; run it without --resume");
  }
  if (j->header.sweep_sha256 != header.sweep_sha256 || j->header.shard != header.shard ||
      j->header.cases != header.cases) {
    throw InputError("--resume: the journal in " + o.out.string() + " is of another sweep" +
                     (j->header.shard != header.shard ? " shard" : "") +
                     " (the sweep file, its base scene or --shard changed); run without "
                     "--resume to start again");
  }
  return kept_cases(std::move(*j), journal, plan, o.retry_failed);
}

std::string cases_jsonl(const sweep::JournalHeader& h, const std::vector<sweep::CaseResult>& cs) {
  std::string out = sweep::journal_header_line(h) + "\n";
  for (const auto& c : cs)
    if (c.status != "not_run") out += sweep::journal_line(c) + "\n";
  return out;
}

// Every file of the sweep into the staging folder: a shard's cases and rows, or the whole
// sweep's results, summary, sensitivity, figures and report.
void write_outputs(const fs::path& dir, const sweep::SweepPlan& plan,
                   const sweep::JournalHeader& header, const std::vector<sweep::CaseResult>& all,
                   const SweepCommandOptions& o) {
  std::vector<sweep::CaseResult> mine;
  for (const auto& c : all)
    if (!o.shard || o.shard->contains(c.id.index)) mine.push_back(c);
  io::write_file_atomic(dir / kSweepCases, cases_jsonl(header, mine));
  io::write_file_atomic(dir / "results.csv", sweep::results_csv(plan, mine));
  if (o.shard) return;  // the summary and figures need every case: `gyrorig sweep merge`
  const auto ranked = sweep::summarize(plan, all);
  io::write_file_atomic(dir / "summary.csv", sweep::summary_csv(plan, ranked));
  if (auto s = sweep::sensitivity_csv(plan, ranked); !s.empty())
    io::write_file_atomic(dir / "sensitivity.csv", s);
  if (o.figures) write_sweep_report(dir, plan, all, ranked);
}

void print_outcome(const sweep::SweepPlan& plan, const std::vector<sweep::CaseResult>& all,
                   const SweepCommandOptions& o, std::size_t simulations) {
  std::size_t failed = 0, run = 0;
  for (const auto& c : all) {
    run += c.status != "not_run";
    failed += c.status != "ok" && c.status != "not_run";
  }
  fmt::print(
      "{}: {} of {} cases ({} design points x {} seeds), {} failed, {} rig simulations -> {}\n",
      plan.spec().name, run, plan.cases(), plan.design().points.size(), plan.spec().seeds, failed,
      simulations, o.out.string());
  if (o.shard) return;
  const auto ranked = sweep::summarize(plan, all);
  fmt::print("\n{}\n{}", sweep::ranked_table(plan, ranked, 20), sweep::best_point(plan, ranked));
}

}  // namespace

void run_sweep_command(const sweep::SweepPlan& plan, const SweepCommandOptions& o) {
  std::optional<sweep::MpiSession> mpi;
  if (o.mpi) mpi.emplace();
  if (mpi && mpi->rank() != 0) {  // a worker: cases in, records out; rank 0 writes
    pipeline::PhysicsCache cache;
    sweep::mpi_farm(
        *mpi, {},
        [&](std::size_t k) { return sweep::case_record(sweep::run_case(plan, k, &cache)); }, {});
    return;
  }
  try {
    io::OutputFolder out(o.out, "sweep", {"--out", {"*"}});
    const sweep::JournalHeader header = header_of(plan, o);
    const fs::path journal_path = out.dir() / kSweepJournal;
    auto done = finished_cases(journal_path, header, plan, o);
    sweep::CaseJournal journal(journal_path, header, false);
    for (const auto& [k, c] : done) journal.append(c);  // the kept cases, then the new ones
    out.add_input("sweep_sha256", header.sweep_sha256);
    std::size_t simulations = 0;
    const auto all =
        run_cases(plan, std::move(done), journal, o, mpi ? &*mpi : nullptr, simulations);
    write_outputs(out.staging(), plan, header, all, o);
    out.publish();
    print_outcome(plan, all, o, simulations);
  } catch (...) {
    // The workers wait for cases that will never come: end them with rank 0.
    if (mpi && mpi->size() > 1) {
      try {
        throw;
      } catch (const std::exception& e) {
        fmt::print(stderr, "gyrorig: sweep failed on rank 0: {}\n", e.what());
      }
      mpi->abort(2);
    }
    throw;
  }
}

void merge_sweep_shards(const std::vector<fs::path>& shard_dirs,
                        const std::optional<std::string>& sweep_file,
                        const SweepCommandOptions& options) {
  Shards s = read_shards(shard_dirs);
  const std::string file = sweep_file.value_or(s.header.sweep_file);
  // The count the shards ran is allowed (they may have had --max-cases) and expected.
  const sweep::SweepPlan plan(sweep::read_sweep_file(file, {s.header.cases, s.header.cases}));
  SweepCommandOptions o = options;
  o.shard.reset();
  const sweep::JournalHeader header = header_of(plan, o);
  if (header.sweep_sha256 != s.header.sweep_sha256) {
    throw InputError(file +
                     ": not the sweep the shards ran (it or its base scene changed); "
                     "give the shards' sweep file with --sweep");
  }
  for (const auto& c : s.cases) {
    if (const std::string why = record_misfit(c, plan); !why.empty())
      throw InputError("gyrorig sweep merge: " + why + " (a shard's cases.jsonl)");
  }
  io::OutputFolder out(o.out, "sweep", {"--out", {"*"}});
  out.add_input("sweep_sha256", header.sweep_sha256);
  write_outputs(out.staging(), plan, header, s.cases, o);
  out.publish();
  print_outcome(plan, s.cases, o, 0);
}

}  // namespace gyrorig::app
