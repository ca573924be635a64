// Sweeps on the paper scene (docs/performance.md "Sweeps"): cases per second of a sensor-only
// sweep (200 cases: 40 Latin-hypercube points of the gyro's noise and scale x 5 seeds, one
// physics shared by all) and of a rig sweep (50 cases: pivot damping x release angle, a
// physics per case), on 1 and 2 threads; and the parts of one case.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "gyrorig/core/allocator.hpp"
#include "gyrorig/sweep/engine.hpp"

namespace {

using namespace gyrorig;

std::string sweep_file(const std::string& name, const std::string& body) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("gyrorig_bench_sweep_" + std::to_string(static_cast<long>(::getpid())) + "_" +
                     name + ".yaml");
  std::ofstream(path) << "sweep: {name: " << name << "}\nbase: " << scene::default_scene_path()
                      << "\n"
                      << body;
  return path.string();
}

const sweep::SweepPlan& sensor_plan() {
  static const sweep::SweepPlan p(sweep::read_sweep_file(sweep_file(
      "sensors",
      "seeds: 5\nsample:\n  count: 40\n  params:\n"
      "    sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: {uniform: [0.005, 0.05]}\n"
      "    sensors.board.gyro.axes.y.scale_V_per_dps: {normal: [0.002, 0.0001]}\n")));
  return p;
}

const sweep::SweepPlan& rig_plan() {
  static const sweep::SweepPlan p(sweep::read_sweep_file(
      sweep_file("rig",
                 "sample:\n  count: 50\n  params:\n"
                 "    rig.pivot.viscous_Nms_per_rad: {log_uniform: [0.005, 0.03]}\n"
                 "    trial.release_deg: {uniform: [-50, -30]}\n")));
  return p;
}

// CPU seconds of every thread of the process (the benchmark's own CPU column counts the main
// thread only).
double process_cpu_s() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void run(benchmark::State& state, const sweep::SweepPlan& plan) {
  sweep::RunOptions o;
  o.threads = static_cast<int>(state.range(0));
  std::size_t sims = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) sims = sweep::run_sweep(plan, o).simulations;
  // What the cases cost in CPU: on an idle machine, `threads` cores run threads / this cases
  // per second.
  state.counters["cpu_ms_per_case"] =
      1e3 * (process_cpu_s() - cpu0) /
      (static_cast<double>(plan.cases()) * static_cast<double>(state.iterations()));
  state.counters["cases_per_s"] = benchmark::Counter(
      static_cast<double>(plan.cases()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["simulations"] = static_cast<double>(sims);
}

// A whole sweep per iteration, on 1 and 2 threads, wall time.
void whole_sweeps(benchmark::internal::Benchmark* b) {
  b->Arg(1)->Arg(2)->Iterations(1)->Repetitions(3)->UseRealTime()->Unit(benchmark::kMillisecond);
}

void BM_SensorOnlySweep(benchmark::State& state) { run(state, sensor_plan()); }
BENCHMARK(BM_SensorOnlySweep)->Apply(whole_sweeps);

void BM_RigSweep(benchmark::State& state) { run(state, rig_plan()); }
BENCHMARK(BM_RigSweep)->Apply(whole_sweeps);

// The parts of one sensor-only case: loading its scene (the base file with the point's
// overrides), and the trial on shared physics.
void BM_CaseScene(benchmark::State& state) {
  const auto& plan = sensor_plan();
  const auto setup = plan.setup(7);
  for (auto _ : state) benchmark::DoNotOptimize(plan.scene(setup));
}
BENCHMARK(BM_CaseScene)->Unit(benchmark::kMillisecond);

void BM_CaseOnSharedPhysics(benchmark::State& state) {
  const auto& plan = sensor_plan();
  pipeline::PhysicsCache cache;
  sweep::run_case(plan, 0, &cache);
  for (auto _ : state) benchmark::DoNotOptimize(sweep::run_case(plan, 7, &cache));
}
BENCHMARK(BM_CaseOnSharedPhysics)->Unit(benchmark::kMillisecond);

}  // namespace

// The engine with the allocator setting gyrorig's main makes, so that the in-process figure
// and the whole process measure the same code.
int main(int argc, char** argv) {
  gyrorig::core::keep_freed_buffers_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
