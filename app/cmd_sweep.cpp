// gyrorig sweep: many trials of one base scene (the sweep file: sweep/sweep_file.hpp), every
// case in memory on all cores, then DIR/results.csv (one row per case), DIR/summary.csv (one
// row per design point, ranked by the objective), DIR/sensitivity.csv for sobol and morris
// samples, and the ranked table with the best point. --case N replays one case alone and
// writes its full trial folder, as `gyrorig run` writes a scene's.
#include <fmt/core.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "calibrate_stage.hpp"
#include "commands.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/sweep/results.hpp"
#include "progress.hpp"
#include "publish.hpp"
#include "simulate_stage.hpp"
#include "sweep_stage.hpp"

namespace gyrorig::app {

namespace {

struct SweepArgs {
  std::string file;
  SweepCommandOptions run;
  std::string out;
  std::optional<std::string> shard;
  std::optional<std::string> case_index;  // as typed: checked against the sweep's cases
  std::optional<std::size_t> max_cases;
  bool no_figures = false;
  std::vector<std::string> merge_dirs;
  std::optional<std::string> merge_sweep;
};

// --case TEXT: a case index of the plan, or InputError naming what was typed and the range.
std::size_t case_index_of(const std::string& text, const sweep::SweepPlan& plan) {
  if (!whole_number_problem(text, 0, plan.cases() - 1).empty()) {
    throw InputError(fmt::format("--case {}: the sweep has {} cases (0 ... {})", core::cut(text),
                                 plan.cases(), plan.cases() - 1));
  }
  return static_cast<std::size_t>(std::stoull(text));
}

// Options that cannot go together, refused before anything is read or written: --case runs
// one case alone (no shard, journal or ranks of its own), and merge takes only its own.
void refuse_conflicts(const SweepArgs& a, bool merging) {
  const std::vector<std::pair<bool, const char*>> run_options = {
      {a.shard.has_value(), "--shard"},
      {a.run.resume, "--resume"},
      {a.run.retry_failed, "--retry-failed"},
      {a.run.mpi, "--mpi"},
      {a.max_cases.has_value(), "--max-cases"}};
  for (const auto& [given, name] : run_options) {
    if (given && merging) {
      throw InputError(std::string("gyrorig sweep merge: ") + name +
                       " is an option of a sweep run, not of merge; give merge its shard "
                       "folders, --out, --sweep and --no-figures only");
    }
    if (given && a.case_index && std::string(name) != "--max-cases") {
      throw InputError("--case " + core::cut(*a.case_index) + " runs one case alone: " + name +
                       " cannot go with it (drop one of the two)");
    }
  }
  if (merging && a.case_index) {
    throw InputError("gyrorig sweep merge: --case is an option of a sweep run, not of merge");
  }
}

// --case N: the case alone, its trial folder written as `gyrorig run` writes a scene's.
void replay_case(const sweep::SweepPlan& plan, std::size_t index, const SweepArgs& args) {
  const sweep::CaseSetup setup = plan.setup(index);
  io::OutputFolder out(args.out, "simulate", {"--out", {"*"}});
  const pipeline::TrialResult trial = sweep::run_case_trial(plan, index);
  add_scene_inputs(out, trial.scene);
  SimulateOptions so;
  so.figures = !args.no_figures;
  write_simulation(trial, out.staging(), so);
  CalibrateOptions co;
  co.method = setup.calibration;
  write_calibration(out.staging(), out.staging() / io::kCalibrationJson, *trial.inputs,
                    *trial.calibration, co, !args.no_figures);
  out.publish();
  const sweep::CaseResult row = sweep::case_result(setup.id, trial);
  fmt::print("case {} (point {}, seed {}): scene seed {}, calibration seed {} -> {}\n{}", index,
             setup.id.point, setup.id.seed, setup.seeds.sensors, setup.seeds.calibration, args.out,
             sweep::results_csv(plan, {row}));
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand(
      "sweep",
      "Design exploration: every case of a sweep file (design points x seeds) simulated,\n"
      "recorded, calibrated and compared with the truth in memory, on all cores (or MPI ranks).\n"
      "Publishes DIR/results.csv, DIR/summary.csv (ranked by the objective, with its 95 %\n"
      "interval and each point's difference to the best: paired when the file's seeds are\n"
      "{count: N, common: true}, Welch's otherwise), DIR/cases.jsonl,\n"
      "the figures and DIR/report.html, and for sobol and morris samples DIR/sensitivity.csv.\n"
      "Keys: scenes/sweeps/README.md; many machines: docs/sweeps.md.");
  cmd->add_option("sweep", args->file, "The sweep file (YAML)")->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "Output folder (created if missing)");
  cmd->add_option("--threads", args->run.threads, "Threads (0: one per core)")
      ->check(whole_number_validator(0, 1024));
  cmd->add_option("--case", args->case_index,
                  "Run case N alone and write its full trial folder to DIR (not with --shard, "
                  "--resume, --retry-failed or --mpi)");
  cmd->add_option("--max-cases", args->max_cases,
                  "Allow up to N cases (default: refuse more than a million)")
      ->check(whole_number_validator(1, SIZE_MAX));
  cmd->add_flag("--resume", args->run.resume,
                "Continue an interrupted sweep in DIR: keep its finished cases, run the rest "
                "(a journal line that fails its CRC is named and its case run again)");
  cmd->add_flag("--retry-failed", args->run.retry_failed,
                "With the journal in DIR: run its failed cases again, keep the others");
  cmd->add_option("--shard", args->shard,
                  "Run shard K of N (cases with index % N == K-1), for `gyrorig sweep merge`");
  cmd->add_flag("--mpi", args->run.mpi,
                "Under mpirun: rank 0 hands cases to the other ranks and writes DIR");
  cmd->add_flag("--no-figures", args->no_figures, "No PNG figures or report.html");
  auto* merge = cmd->add_subcommand(
      "merge",
      "Join the folders of `gyrorig sweep --shard K/N` runs into the files one run of\n"
      "the whole sweep writes. Each shard is checked against its manifest.json first\n"
      "(every file's size and sha256); a folder without one is refused.");
  merge->add_option("dirs", args->merge_dirs, "The shard folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out,-o", args->out, "Output folder")->required();
  merge->add_flag("--no-figures", args->no_figures, "No PNG figures or report.html");
  merge
      ->add_option("--sweep", args->merge_sweep,
                   "The sweep file (default: the path the shards recorded)")
      ->check(CLI::ExistingFile);
  cmd->callback([args, merge] {
    args->run.out = args->out;
    args->run.figures = !args->no_figures;
    refuse_conflicts(*args, merge->parsed());
    if (merge->parsed()) {
      std::vector<std::filesystem::path> dirs(args->merge_dirs.begin(), args->merge_dirs.end());
      merge_sweep_shards(dirs, args->merge_sweep, args->run);
      return;
    }
    if (args->file.empty()) throw InputError("gyrorig sweep: give the sweep file (SWEEP.yaml)");
    if (args->out.empty()) throw InputError("gyrorig sweep: give the output folder with --out");
    if (args->run.retry_failed) args->run.resume = true;
    if (args->shard) args->run.shard = batch::parse_shard(*args->shard);
    // Everything is checked before a case runs or a file is written.
    sweep::ReadOptions opt;
    opt.max_cases = args->max_cases;
    const sweep::SweepPlan plan(sweep::read_sweep_file(args->file, opt));
    if (args->case_index) {
      replay_case(plan, case_index_of(*args->case_index, plan), *args);
    } else {
      run_sweep_command(plan, args->run);
    }
  });
}

}  // namespace gyrorig::app
