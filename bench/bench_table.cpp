// The rate table's physics: one trial of the shipped campaign (scenes/campaigns/
// rate_table_idg300.yaml: +-10 ... +-300 deg/s, 20 steps of a 2 s ramp and a 10 s dwell, the
// table's errors of scenes/rate_table_idg300.yaml, 250 s of truth at 2000 Hz). A campaign of
// 6 mountings x 3 repeats runs 18 of these; the target is the whole campaign in 10 s
// on 2 cores. Run: build/<dir>/bench/bench_table (figures in docs/performance.md).
#include <benchmark/benchmark.h>

#include "gyrorig/sim/rate_table.hpp"

namespace {

using gyrorig::sim::RateTableRun;
using gyrorig::sim::RateTableSpec;

RateTableSpec campaign_trial() {
  RateTableSpec s;
  s.sensitive_axis = gyrorig::sim::TableAxis::kY;
  for (const double r : {10.0, 20.0, 30.0, 50.0, 75.0, 100.0, 150.0, 200.0, 250.0, 300.0}) {
    for (const double sign : {1.0, -1.0}) s.steps.push_back({sign * r, 2.0, 10.0});
  }
  s.rate_stability_ppm = 10.0;
  s.rate_ripple_ppm = 5.0;
  s.axis_tilt_deg = 0.01;
  s.wobble_deg = 0.02;
  return s;
}

void BM_TableTrial250s(benchmark::State& state) {
  const RateTableSpec spec = campaign_trial();
  RateTableRun run;
  run.integrator_accuracy = 1e-8;  // the shipped scene's
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto trace = gyrorig::sim::simulate_rate_table(spec, run);
    samples = trace.t_s.size();
    benchmark::DoNotOptimize(trace.imu_w_I_rad_s.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["x_real_time"] = benchmark::Counter(
      250.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TableTrial250s)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
