// A whole trial of the paper scene, split where its time goes: the compute (physics, sensors,
// calibration, in memory) against what the command line adds (formatting and writing the
// simulate files, parsing them back, writing calibration.json). docs/performance.md "A trial
// end to end" compares these with the two processes `simulate --no-figures` and
// `calibrate --no-figures`.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "calibrate_stage.hpp"
#include "gyrorig/io/calibration_json.hpp"
#include "gyrorig/io/recording_files.hpp"
#include "gyrorig/io/truth_files.hpp"
#include "gyrorig/pipeline/trial.hpp"
#include "simulate_stage.hpp"

namespace {

using namespace gyrorig;

const scene::Scene& paper() {
  static const scene::Scene s = scene::load_scene(scene::default_scene_path());
  return s;
}

const pipeline::TrialResult& trial() {
  static const pipeline::TrialResult t = pipeline::run_trial(paper());
  return t;
}

std::filesystem::path scratch() {
  static const auto d = std::filesystem::temp_directory_path() /
                        ("gyrorig_bench_trial_" + std::to_string(static_cast<long>(::getpid())));
  return d;
}

void BM_Physics(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::simulate_physics(paper()));
  state.SetLabel("RigModel build + 82.6 s at 2 kHz + the second-order comparison");
}
BENCHMARK(BM_Physics)->Unit(benchmark::kMillisecond);

void BM_Sensors(benchmark::State& state) {
  const auto& p = *trial().physics;
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::record_sensors(paper(), p.motion, 1));
  state.SetLabel("the suite and the logger, pot static holds, gyro truth");
}
BENCHMARK(BM_Sensors)->Unit(benchmark::kMillisecond);

void BM_CalibrateInMemory(benchmark::State& state) {
  for (auto _ : state) {
    const auto in =
        pipeline::calibration_inputs(pipeline::lab_recording(paper(), trial().sensors), {});
    benchmark::DoNotOptimize(calib::calibrate(in.input, {}));
  }
  state.SetLabel("mapping + calibrate, 400 bootstrap replicates");
}
BENCHMARK(BM_CalibrateInMemory)->Unit(benchmark::kMillisecond);

void BM_TrialInMemory(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::run_trial(paper()));
  state.SetLabel("the compute: physics + sensors + calibration + comparison");
}
BENCHMARK(BM_TrialInMemory)->Unit(benchmark::kMillisecond);

void BM_WriteSimulateFiles(benchmark::State& state) {
  app::SimulateOptions o;
  o.figures = false;
  for (auto _ : state) app::write_simulation(trial(), scratch(), o);
  state.SetLabel(
      "truth.csv (resampled), recording.csv/json, pot_static.csv, truth.json, scene.yaml");
}
BENCHMARK(BM_WriteSimulateFiles)->Unit(benchmark::kMillisecond);

void BM_FormatRecordingCsv(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(io::recording_csv(trial().sensors.recording));
}
BENCHMARK(BM_FormatRecordingCsv)->Unit(benchmark::kMillisecond);

void BM_FormatTruthCsv(benchmark::State& state) {
  const auto t = sim::resample(trial().physics->trace, 200.0);
  for (auto _ : state) benchmark::DoNotOptimize(io::truth_csv(t));
}
BENCHMARK(BM_FormatTruthCsv)->Unit(benchmark::kMillisecond);

void BM_LoadCalibrationInputs(benchmark::State& state) {
  app::SimulateOptions o;
  o.figures = false;
  app::write_simulation(trial(), scratch(), o);
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::load_calibration_inputs(scratch(), {}));
  state.SetLabel("parse recording.csv, recording.json, pot_static.csv");
}
BENCHMARK(BM_LoadCalibrationInputs)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
