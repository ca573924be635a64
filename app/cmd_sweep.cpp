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
#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/sweep/results.hpp"
#include "progress.hpp"
#include "simulate_stage.hpp"

namespace gyrorig::app {

namespace {

struct SweepArgs {
  std::string file;
  std::string out;
  int threads = 0;
  std::optional<std::size_t> case_index;
  std::optional<std::size_t> max_cases;
  bool no_figures = false;
};

// The sweep's files, each written whole (temporary file and rename). Kept in one place: the
// transactional output folder (io::OutputFolder) replaces it.
void write_sweep_files(const std::filesystem::path& dir,
                       const std::vector<std::pair<std::string, std::string>>& files) {
  io::ensure_directory(dir);
  for (const auto& [name, text] : files) io::write_file_atomic(dir / name, text);
}

// --case N: the case alone, its trial folder written as `gyrorig run` writes a scene's.
void replay_case(const sweep::SweepPlan& plan, std::size_t index, const SweepArgs& args) {
  if (index >= plan.cases()) {
    throw InputError(fmt::format("--case {}: the sweep has {} cases (0 ... {})", index,
                                 plan.cases(), plan.cases() - 1));
  }
  const sweep::CaseSetup setup = plan.setup(index);
  const pipeline::TrialResult trial = sweep::run_case_trial(plan, index);
  SimulateOptions so;
  so.figures = !args.no_figures;
  write_simulation(trial, args.out, so);
  CalibrateOptions co;
  co.method = setup.calibration;
  write_calibration(args.out, *trial.inputs, *trial.calibration, co, !args.no_figures);
  const sweep::CaseResult row = sweep::case_result(setup.id, trial);
  fmt::print("case {} (point {}, seed {}): scene seed {}, calibration seed {} -> {}\n{}", index,
             setup.id.point, setup.id.seed, setup.seeds.sensors, setup.seeds.calibration, args.out,
             sweep::results_csv(plan, {row}));
}

void run_all(const sweep::SweepPlan& plan, const SweepArgs& args) {
  sweep::RunOptions ro;
  ro.threads = args.threads;
  sweep::SweepRun run;
  {
    Progress progress(fmt::format("sweep {}", plan.spec().name), plan.cases());
    ro.progress = [&](double, std::size_t done) { progress.items_done(done); };
    run = sweep::run_sweep(plan, ro);
  }
  const auto ranked = sweep::summarize(plan, run.cases);
  std::vector<std::pair<std::string, std::string>> files = {
      {"results.csv", sweep::results_csv(plan, run.cases)},
      {"summary.csv", sweep::summary_csv(plan, ranked)}};
  if (auto s = sweep::sensitivity_csv(plan, ranked); !s.empty()) {
    files.emplace_back("sensitivity.csv", std::move(s));
  }
  write_sweep_files(args.out, files);
  std::size_t failed = 0;
  for (const auto& c : run.cases) failed += c.status != "ok";
  fmt::print("{}: {} cases ({} design points x {} seeds), {} failed, {} rig simulations -> {}\n\n",
             plan.spec().name, plan.cases(), plan.design().points.size(), plan.spec().seeds, failed,
             run.simulations, args.out);
  fmt::print("{}\n{}", sweep::ranked_table(plan, ranked, 20), sweep::best_point(plan, ranked));
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand(
      "sweep",
      "Design exploration: every case of a sweep file (design points x seeds) simulated,\n"
      "recorded, calibrated and compared with the truth in memory, on all cores. Writes\n"
      "DIR/results.csv, DIR/summary.csv (ranked by the objective) and, for sobol and morris\n"
      "samples, DIR/sensitivity.csv. The sweep file's keys: scenes/sweeps/README.md.");
  cmd->add_option("sweep", args->file, "The sweep file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "Output folder (created if missing)")->required();
  cmd->add_option("--threads", args->threads, "Threads (0: one per core)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--case", args->case_index,
                  "Run case N alone and write its full trial folder to DIR");
  cmd->add_option("--max-cases", args->max_cases,
                  "Allow up to N cases (default: refuse more than a million)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-figures", args->no_figures, "With --case: no PNG figures");
  cmd->callback([args] {
    // Everything is checked before a case runs or a file is written.
    sweep::ReadOptions opt;
    opt.max_cases = args->max_cases;
    const sweep::SweepPlan plan(sweep::read_sweep_file(args->file, opt));
    if (args->case_index) {
      replay_case(plan, *args->case_index, *args);
    } else {
      run_all(plan, *args);
    }
  });
}

}  // namespace gyrorig::app
