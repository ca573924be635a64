// A dataset trial split where its time goes (docs/performance.md "Datasets"): the pipeline's
// own trial (a sensor-only trial: the physics cached, as in a dataset of gyro tolerances), the
// record made from it (truth resampled, truth.json and its labels; with 30 frames), its
// compression on the worker, and the writer thread's part: the journal frame and adding the
// record to dataset.h5, with and without compression. One thread each, so the ratios do not
// depend on the machine's load the way a whole `gyrorig dataset` run's wall time does.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "gyrorig/dataset/build.hpp"
#include "gyrorig/dataset/hdf5_writer.hpp"
#include "gyrorig/dataset/spec.hpp"
#include "gyrorig/dataset/trials.hpp"
#include "gyrorig/scene/scene.hpp"

namespace {

using namespace gyrorig;

std::filesystem::path scratch() {
  static const auto d = std::filesystem::temp_directory_path() /
                        ("gyrorig_bench_dataset_" + std::to_string(static_cast<long>(::getpid())));
  std::filesystem::create_directories(d);
  return d;
}

dataset::DatasetSpec read_spec(const std::string& name, const std::string& extra) {
  const auto path = scratch() / (name + ".yaml");
  std::ofstream(path) << "dataset: {name: " << name << "}\nbase: " << scene::default_scene_path()
                      << "\ntrials: 1000\nseed: 3\nparams:\n"
                         "  sensors.board.gyro.axes.y.scale_V_per_dps: {normal: [0.002, "
                         "0.0001]}\n"
                      << extra;
  return dataset::read_dataset_spec(path.string());
}

const dataset::DatasetSpec& spec() {
  static const dataset::DatasetSpec s = read_spec("bench", "");
  return s;
}

// The same with the camera's 30 frames a trial (640 x 480, the paper scene's camera).
const dataset::DatasetSpec& frames_spec() {
  static const dataset::DatasetSpec s =
      read_spec("frames", "include: [recording, truth, frames]\nframes: {count: 30, fps: 30}\n");
  return s;
}

pipeline::PhysicsCache& cache() {
  static pipeline::PhysicsCache c(4);
  return c;
}

void BM_PipelineTrial(benchmark::State& state) {
  std::size_t id = 0;
  for (auto _ : state) {
    const auto draw = dataset::draw_trial(spec(), id++ % 1000);
    pipeline::TrialOptions o;
    o.calibration = draw.calibration;
    o.cache = &cache();
    benchmark::DoNotOptimize(
        pipeline::run_trial(scene::load_scene(spec().base, draw.overrides), o));
  }
  state.SetLabel("the scene with the trial's draws, sensors and calibration (physics cached)");
}
BENCHMARK(BM_PipelineTrial)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_DatasetTrial(benchmark::State& state) {
  std::size_t id = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(dataset::run_dataset_trial(spec(), id++ % 1000, &cache()));
  state.SetLabel("the pipeline's trial and its record, as a worker thread makes it");
}
BENCHMARK(BM_DatasetTrial)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_DatasetTrialWithFrames(benchmark::State& state) {
  std::size_t id = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(dataset::run_dataset_trial(frames_spec(), id++ % 1000, &cache()));
  state.SetLabel("the same and 30 frames drawn (OSMesa, 640 x 480, one context a trial)");
}
BENCHMARK(BM_DatasetTrialWithFrames)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_CompressRecord(benchmark::State& state) {
  const dataset::TrialRecord r = dataset::run_dataset_trial(spec(), 0, &cache());
  for (auto _ : state) {
    dataset::TrialRecord copy = r;
    dataset::compress_record(copy);
    benchmark::DoNotOptimize(copy);
  }
  state.SetLabel("shuffle + deflate of every column (libdeflate), on the worker");
}
BENCHMARK(BM_CompressRecord)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// What the writer thread adds besides the file: the record as bytes and its journal frame.
void BM_JournalAppend(benchmark::State& state) {
  dataset::TrialRecord r = dataset::run_dataset_trial(spec(), 0, &cache());
  dataset::compress_record(r);
  const auto path = scratch() / "journal.records";
  {
    dataset::RecordFileWriter journal(path, dataset::record_header(spec(), {}));
    std::size_t id = 0;
    std::string buffer;
    for (auto _ : state) {
      dataset::serialize_record(r, buffer);
      journal.append(id++, false, buffer);
    }
  }
  std::filesystem::remove(path);
  state.SetLabel("serialize_record into the kept buffer + one writev(2) of its frame");
}
BENCHMARK(BM_JournalAppend)->Unit(benchmark::kMillisecond)->Iterations(150);

// 150 trials each (about 170 MB compressed, 360 MB not): a bounded file, so the page cache's
// write-back does not become what is measured.
void BM_WriterAdd(benchmark::State& state) {
  const bool compress = state.range(0) != 0;
  dataset::TrialRecord r = dataset::run_dataset_trial(spec(), 0, &cache());
  if (compress) dataset::compress_record(r);
  dataset::Hdf5Writer w(scratch() / "writer.h5", spec(), {compress});
  std::size_t id = 0;
  for (auto _ : state) {
    dataset::TrialRecord copy = r;
    copy.id = id++;
    w.add(copy);
  }
  w.finish();
  std::filesystem::remove(scratch() / "writer.h5");
  state.SetLabel(compress ? "the chunks made on the worker, copied" : "--no-compress");
}
BENCHMARK(BM_WriterAdd)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(150);

}  // namespace

BENCHMARK_MAIN();
