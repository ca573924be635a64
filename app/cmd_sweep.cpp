// gyrorig sweep: many trials of one base scene (the sweep file: sweep/sweep_file.hpp), every
// case in memory on all cores, then DIR/results.csv (one row per case), DIR/summary.csv (one
// row per design point, ranked by the objective), DIR/sensitivity.csv for sobol and morris
// samples, and the ranked table with the best point. --case N replays one case alone and
// writes its full trial folder, as `gyrorig run` writes a scene's.
#include <fmt/core.h>

#include <filesystem>
#include <optional>

#include "calibrate_stage.hpp"
#include "commands.hpp"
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
  std::optional<std::size_t> case_index;
  std::optional<std::size_t> max_cases;
  bool no_figures = false;
  std::vector<std::string> merge_dirs;
  std::optional<std::string> merge_sweep;
};

// --case N: the case alone, its trial folder written as `gyrorig run` writes a scene's.
void replay_case(const sweep::SweepPlan& plan, std::size_t index, const SweepArgs& args) {
  if (index >= plan.cases()) {
    throw InputError(fmt::format("--case {}: the sweep has {} cases (0 ... {})", index,
                                 plan.cases(), plan.cases() - 1));
  }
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
      "Publishes DIR/results.csv, DIR/summary.csv (ranked by the objective), DIR/cases.jsonl,\n"
      "the figures and DIR/report.html, and for sobol and morris samples DIR/sensitivity.csv.\n"
      "Keys: scenes/sweeps/README.md; many machines: docs/sweeps.md.");
  cmd->add_option("sweep", args->file, "The sweep file (YAML)")->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "Output folder (created if missing)");
  cmd->add_option("--threads", args->run.threads, "Threads (0: one per core)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--case", args->case_index,
                  "Run case N alone and write its full trial folder to DIR");
  cmd->add_option("--max-cases", args->max_cases,
                  "Allow up to N cases (default: refuse more than a million)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", args->run.resume,
                "Continue an interrupted sweep in DIR: keep its finished cases, run the rest");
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
      "the whole sweep writes.");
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
    if (merge->parsed()) {
      std::vector<std::filesystem::path> dirs(args->merge_dirs.begin(), args->merge_dirs.end());
      merge_sweep_shards(dirs, args->merge_sweep, args->run);
      return;
    }
    if (args->file.empty()) throw InputError("gyrorig sweep: give the sweep file (SWEEP.yaml)");
    if (args->out.empty()) throw InputError("gyrorig sweep: give the output folder with --out");
    if (args->run.retry_failed) args->run.resume = true;
    if (args->shard) args->run.shard = sweep::parse_shard(*args->shard);
    // Everything is checked before a case runs or a file is written.
    sweep::ReadOptions opt;
    opt.max_cases = args->max_cases;
    const sweep::SweepPlan plan(sweep::read_sweep_file(args->file, opt));
    if (args->case_index) {
      replay_case(plan, *args->case_index, *args);
    } else {
      run_sweep_command(plan, args->run);
    }
  });
}

}  // namespace gyrorig::app
