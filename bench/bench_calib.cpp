// Speed of the calibration: the whole pipeline on a default-sized recording (60 s at 200 Hz,
// two gyro axes, 400 bootstrap replicates), its heaviest steps, and the file-to-JSON stage on
// a simulated recording. Run: build/<dir>/bench/bench_calib --benchmark_min_time=1
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "../tests/calib_synthetic.hpp"
#include "calibrate_stage.hpp"
#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/calib/zplp.hpp"
#include "gyrorig/scene/scene.hpp"
#include "simulate_stage.hpp"

namespace {

using namespace gyrorig;

calib::test::SyntheticSpec two_gyros() {
  calib::test::SyntheticSpec s;
  calib::test::SyntheticGyro b;
  b.name = "board_gyro_x";
  b.kc_V_per_dps = -0.00083;
  b.zb_V = 1.3;
  b.delay_s = 0.004;
  s.gyros.push_back(b);
  return s;
}

void BM_CalibratePipeline60sTwoGyros(benchmark::State& state) {
  const auto syn = calib::test::make_synthetic(two_gyros(), 1);
  const calib::CalibrationOptions opt;
  for (auto _ : state) {
    auto r = calib::calibrate(syn.input, opt);
    benchmark::DoNotOptimize(r.gyros.back().least_squares.value);
  }
  state.SetLabel("12000 samples, 2 gyros, 400 replicates");
}
BENCHMARK(BM_CalibratePipeline60sTwoGyros)->Unit(benchmark::kMillisecond);

void BM_CalibrateWithoutBootstrapWork(benchmark::State& state) {
  // The same with the fewest replicates allowed: what the bootstrap costs is the difference.
  const auto syn = calib::test::make_synthetic(two_gyros(), 1);
  calib::CalibrationOptions opt;
  opt.bootstrap_replicates = 20;
  for (auto _ : state) {
    auto r = calib::calibrate(syn.input, opt);
    benchmark::DoNotOptimize(r.gyros.back().least_squares.value);
  }
}
BENCHMARK(BM_CalibrateWithoutBootstrapWork)->Unit(benchmark::kMillisecond);

void BM_ZeroPhaseFilter12000(benchmark::State& state) {
  const auto d = calib::design_zplp(200.0, 4.0, 8.0, 60.0);
  const auto syn = calib::test::make_synthetic(calib::test::SyntheticSpec{}, 1);
  for (auto _ : state) {
    auto y = calib::zero_phase_filter(d, syn.input.gyros[0].V);
    benchmark::DoNotOptimize(y.data());
  }
  state.SetLabel("183 taps, forward and backward");
}
BENCHMARK(BM_ZeroPhaseFilter12000)->Unit(benchmark::kMillisecond);

// A simulated folder of the paper's IDG-300 scene, made once.
const std::filesystem::path& simulated_folder() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() /
                   ("gyrorig_bench_calib_" + std::to_string(static_cast<long>(::getpid())));
    app::simulate_scene(scene::load_scene(scene::default_scene_path()), d, {});
    return d;
  }();
  return dir;
}

void BM_CalibrateDirectoryPaperScene(benchmark::State& state) {
  const auto& dir = simulated_folder();
  app::CalibrateOptions o;
  for (auto _ : state) {
    auto j = app::calibrate_directory(dir, o, false);
    benchmark::DoNotOptimize(j.size());
  }
  state.SetLabel("read recording.csv (77.6 s), calibrate, write calibration.json");
}
BENCHMARK(BM_CalibrateDirectoryPaperScene)->Unit(benchmark::kMillisecond);

void BM_CalibrateDirectoryWithFigures(benchmark::State& state) {
  const auto& dir = simulated_folder();
  app::CalibrateOptions o;
  for (auto _ : state) {
    auto j = app::calibrate_directory(dir, o, true);
    benchmark::DoNotOptimize(j.size());
  }
  state.SetLabel("as above plus the three PLplot figures");
}
BENCHMARK(BM_CalibrateDirectoryWithFigures)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
