// gyrorig run: the main job. Simulates each scene, calibrates the recording as a lab would
// (from the recorded files only), adds a few frames, and prints the paper's Table 1 beside
// gyrorig's estimates and the as-built truth that the simulation knows.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "calibrate_stage.hpp"
#include "commands.hpp"
#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/calibration_json.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "gyrorig/pipeline/trial.hpp"
#include "gyrorig/renders_gl/renderer.hpp"
#include "progress.hpp"
#include "publish.hpp"
#include "render_stage.hpp"
#include "simulate_stage.hpp"

namespace gyrorig::app {

namespace {

using nlohmann::json;

// Table 1 of the paper (V/(deg/s)); it prints magnitudes: the IDG-500's output was inverted.
std::optional<double> paper_table1_V_per_dps(const std::string& part) {
  if (part == "IDG-300") return 0.0019;
  if (part == "IDG-500") return 0.00083;
  return std::nullopt;
}

using io::number_or_null;

std::string mV(const json& v) {
  return v.is_number() ? fmt::format("{:+.4f}", v.get<double>() * 1e3) : std::string("-");
}

std::string interval_mV(const json& ci) {
  if (!ci.is_array() || !ci[0].is_number() || !ci[1].is_number()) return "-";
  return fmt::format("[{:+.4f}, {:+.4f}]", ci[0].get<double>() * 1e3, ci[1].get<double>() * 1e3);
}

struct Row {
  std::string scene, channel, part, polarity, verdict;
  json spec, paper, truth, hist, ls, ls_ci, zb, zb_truth;
  bool truth_in_ci = false;
};

// The Table 1 rows of one trial, from its typed calibration and comparison with the truth.
std::vector<Row> rows_of(const pipeline::TrialResult& trial) {
  std::vector<Row> rows;
  for (const auto& g : trial.calibration->gyros) {
    const pipeline::ChannelComparison& cmp = *trial.comparison->channel(g.name);
    Row r;
    r.scene = trial.scene.name;
    r.channel = g.name;
    r.part = g.datasheet.part;
    r.spec = number_or_null(g.datasheet.nominal_scale_V_per_dps);
    if (auto p = paper_table1_V_per_dps(r.part)) r.paper = *p;
    r.truth = cmp.truth_scale_V_per_dps;
    r.zb_truth = cmp.truth_zero_bias_V;
    r.hist = number_or_null(g.histogram_mode.value);
    r.ls = number_or_null(g.least_squares.value);
    r.ls_ci = json::array(
        {number_or_null(g.least_squares.ci95_lo), number_or_null(g.least_squares.ci95_hi)});
    r.zb = number_or_null(g.zero_bias_V.value);
    r.polarity = core::to_string(cmp.polarity);
    r.verdict = core::to_string(cmp.verdict);
    r.truth_in_ci = cmp.method("least_squares")->covers;
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string comparison_table(const std::vector<Row>& rows) {
  std::string out =
      "Table 1 of the paper against gyrorig: scale factor Kc in mV/(deg/s), zero bias ZB in V\n";
  out += fmt::format("{:<22} {:<8} {:>8} {:>8} {:>10} {:>10} {:>22} {:>10} {:>8} {:>8}  {}\n",
                     "channel", "part", "spec", "paper", "hist.mode", "LS", "LS 95% interval",
                     "truth", "ZB", "ZB true", "verdict");
  for (const auto& r : rows) {
    out += fmt::format(
        "{:<22} {:<8} {:>8} {:>8} {:>10} {:>10} {:>22} {:>10} {:>8} {:>8}  {} ({}{})\n", r.channel,
        r.part, mV(r.spec),
        r.paper.is_number() ? fmt::format("{:.2f}", r.paper.get<double>() * 1e3) : "-", mV(r.hist),
        mV(r.ls), interval_mV(r.ls_ci), mV(r.truth),
        r.zb.is_number() ? fmt::format("{:.4f}", r.zb.get<double>()) : "-",
        r.zb_truth.is_number() ? fmt::format("{:.4f}", r.zb_truth.get<double>()) : "-", r.verdict,
        r.polarity, r.truth_in_ci ? ", truth inside the interval" : ", truth OUTSIDE the interval");
  }
  out +=
      "(paper: magnitudes as printed in its Table 1; truth: the simulated board's as-built "
      "scale along the\n pivot axis and its output at rest)\n";
  return out;
}

json row_json(const Row& r) {
  return {{"scene", r.scene},
          {"channel", r.channel},
          {"part", r.part},
          {"specification_V_per_dps", r.spec},
          {"paper_V_per_dps", r.paper},
          {"histogram_mode_V_per_dps", r.hist},
          {"least_squares_V_per_dps", r.ls},
          {"least_squares_ci95", r.ls_ci},
          {"truth_V_per_dps", r.truth},
          {"truth_inside_ci95", r.truth_in_ci},
          {"zero_bias_V", r.zb},
          {"zero_bias_truth_V", r.zb_truth},
          {"polarity", r.polarity},
          {"verdict", r.verdict}};
}

// One scene in memory (physics, sensors, calibration, comparison), then its simulate files
// and frames. Frames are skipped, with a warning, where OpenGL cannot be had.
pipeline::TrialResult run_scene(const scene::Scene& s, const std::filesystem::path& dir,
                                bool frames, bool figures) {
  pipeline::TrialResult trial;
  {
    Progress progress("simulating " + s.name);
    pipeline::TrialOptions topt;
    topt.progress = [&](double f) { progress.update(f); };
    trial = pipeline::run_trial(s, topt);
  }
  SimulateOptions sim_opt;
  sim_opt.figures = figures;
  if (frames) {
    // A few frames: enough to see the rig and the swing, cheap next to the physics.
    RenderOptions ro;
    ro.fps = 10.0;
    ro.duration_s = 2.0;
    ro.animation = false;
    sim_opt.frames = ro;
  }
  try {
    write_simulation(trial, dir, sim_opt);
  } catch (const renders::GlUnavailable& e) {
    fmt::print(stderr, "gyrorig: warning: frames skipped, no OpenGL: {}\n", e.what());
  }
  return trial;
}

}  // namespace

void add_run_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> scenes;
    std::string out;
    std::optional<std::uint64_t> seed;
    std::vector<std::string> sets;
    bool no_frames = false;
    bool no_figures = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "run",
      "The main job: simulate each scene, calibrate its recording from the recorded files only,\n"
      "render a few frames, and print the paper's Table 1 beside gyrorig's estimates and the\n"
      "as-built truth. Each scene goes to DIR/<scene name>/; DIR/summary.json holds the table.");
  cmd->add_option("scenes", args->scenes,
                  "Scene files (default: the paper's two boards, IDG-300 and IDG-500)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "Output folder (created if missing)")->required();
  cmd->add_option("--seed", args->seed, "Seed of every random stream (overrides the scenes')")
      ->check(seed_validator());
  cmd->add_option("--set", args->sets,
                  "Override a scene key in every scene (repeatable, each key once)");
  cmd->add_flag("--no-frames", args->no_frames, "Skip the rendered frames");
  cmd->add_flag("--no-figures", args->no_figures, "Skip the PNG figures (numbers only)");
  cmd->callback([args] {
    std::vector<std::string> paths = args->scenes;
    if (paths.empty()) {
      const auto dir = std::filesystem::path(scene::default_scene_path()).parent_path();
      paths = {(dir / "paper_idg300.yaml").string(), (dir / "paper_idg500.yaml").string()};
    }
    // Every scene is validated before anything is simulated or written.
    std::vector<scene::Scene> scenes;
    for (const auto& p : paths)
      scenes.push_back(load_scene_with_overrides(p, args->seed, args->sets));
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (scenes[i].name == scenes[j].name) {
          throw InputError(
              fmt::format("{} and {} share the scene name '{}': each scene needs "
                          "its own output folder",
                          scenes[j].file, scenes[i].file, scenes[i].name));
        }
      }
    }
    io::OutputFolder out(args->out, "run", {"--out", {"*"}});
    std::vector<Row> rows;
    for (const auto& s : scenes) {
      const auto dir = out.staging() / s.name;
      add_scene_inputs(out, s, s.name + "/");
      fmt::print("== {} -> {}\n", s.name, (out.dir() / s.name).string());
      const pipeline::TrialResult trial = run_scene(s, dir, !args->no_frames, !args->no_figures);
      const json calibration =
          write_calibration(dir, dir / io::kCalibrationJson, *trial.inputs, *trial.calibration,
                            CalibrateOptions{}, !args->no_figures);
      const std::string refs = format_references_table(calibration);
      fmt::print("{}\n{}\n{}", format_table1(calibration), format_budget_table(calibration),
                 refs.empty() ? "" : refs + "\n");
      auto r = rows_of(trial);
      rows.insert(rows.end(), r.begin(), r.end());
    }
    json summary = {{"format", io::kRunSummaryFormat}, {"rows", json::array()}};
    for (const auto& r : rows) summary["rows"].push_back(row_json(r));
    io::write_file_atomic(out.staging() / io::kRunSummaryJson, summary.dump(2) + "\n");
    out.publish();
    fmt::print("\n{}", comparison_table(rows));
  });
}

}  // namespace gyrorig::app
