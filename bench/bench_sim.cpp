// The physics' speed: the default trial's 60 s of swing with the 2 kHz truth trace (target:
// under 120 ms, 500x real time, on one core), the accuracy setting against speed and against
// the energy and period errors, the model build and the resampling to the logger's rate.
// Run: build/<dir>/bench/bench_sim (figures in docs/performance_physics.md).
#include <benchmark/benchmark.h>

#include <cmath>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sim/rig_model.hpp"

namespace {

using gyrorig::sim::RigModel;
using gyrorig::sim::RigSpec;
using gyrorig::sim::TrialSpec;
using gyrorig::sim::TruthTrace;

using gyrorig::core::kPi;

// The default trial, made to run exactly 60 s after an immediate release.
TrialSpec minute(double accuracy) {
  TrialSpec t;
  t.rest_s = 0.0;
  t.max_duration_s = 60.0;
  t.stop_amplitude_deg = 0.0;
  t.integrator_accuracy = accuracy;
  return t;
}

double accuracy_of(const benchmark::State& state) {
  return std::pow(10.0, -static_cast<double>(state.range(0)));
}

// The paper rig with all its losses, at 10^-range(0).
void BM_Swing60s(benchmark::State& state) {
  const RigModel model{RigSpec{}};
  const TrialSpec trial = minute(accuracy_of(state));
  std::size_t samples = 0;
  for (auto _ : state) {
    const TruthTrace tr = model.simulate(trial);
    samples = tr.size();
    benchmark::DoNotOptimize(tr.theta_rad.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["x_real_time"] = benchmark::Counter(60.0 * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Swing60s)->Arg(7)->Unit(benchmark::kMillisecond);  // the default accuracy
BENCHMARK(BM_Swing60s)->DenseRange(5, 10)->Unit(benchmark::kMillisecond);

// Without losses from -40 deg: the errors the validation tests bound, as counters. Energy:
// worst |E - E0| / E0 over the trace with E = I w^2 / 2 + m g d (1 - cos theta); period: the
// mean over the minute against 4 K(sin 20 deg) / omega_n.
void BM_LosslessErrors(benchmark::State& state) {
  RigSpec s;
  s.pivot.viscous_Nms_per_rad = 0.0;
  s.pivot.coulomb_Nm = 0.0;
  s.pivot.air_drag_Nms2_per_rad2 = 0.0;
  const RigModel model(s);
  TrialSpec trial = minute(accuracy_of(state));
  trial.release_deg = 40.0;
  TruthTrace tr;
  for (auto _ : state) {
    tr = model.simulate(trial);
    benchmark::DoNotOptimize(tr.theta_rad.data());
  }
  const auto& c = model.constants();
  const double mgd = c.mass_kg * c.gravity_effective_m_s2 * c.com_distance_m;
  const double e0 = mgd * (1 - std::cos(tr.theta_rad[0]));
  double worst = 0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const double w = tr.omega_rad_s[k];
    const double e = 0.5 * c.inertia_pivot_kg_m2 * w * w + mgd * (1 - std::cos(tr.theta_rad[k]));
    worst = std::max(worst, std::abs(e - e0) / e0);
  }
  double first = -1, last = 0;
  int crossings = 0;
  for (std::size_t k = 1; k < tr.size(); ++k) {
    const double a = tr.theta_rad[k - 1], b = tr.theta_rad[k];
    if (a > 0 && b <= 0) {
      last = tr.t_s[k - 1] + (tr.t_s[k] - tr.t_s[k - 1]) * a / (a - b);
      if (first < 0) first = last;
      ++crossings;
    }
  }
  const double period = (last - first) / (crossings - 1);
  const double exact = 4 * std::comp_ellint_1(std::sin(20 * kPi / 180)) / c.omega_n_rad_s;
  state.counters["energy_err"] = worst;
  state.counters["period_err"] = std::abs(period / exact - 1);
}
BENCHMARK(BM_LosslessErrors)->DenseRange(5, 10)->Unit(benchmark::kMillisecond);

void BM_BuildModel(benchmark::State& state) {
  for (auto _ : state) {
    const RigModel model{RigSpec{}};
    benchmark::DoNotOptimize(model.constants().omega_n_rad_s);
  }
}
BENCHMARK(BM_BuildModel)->Unit(benchmark::kMicrosecond);

// truth.csv's rate: 2 kHz -> 200 Hz picks every 10th sample; 2 kHz -> 300 Hz interpolates.
void BM_Resample(benchmark::State& state) {
  const TruthTrace tr = RigModel{RigSpec{}}.simulate(minute(1e-6));
  const double rate = static_cast<double>(state.range(0));
  for (auto _ : state) {
    const TruthTrace out = gyrorig::sim::resample(tr, rate);
    benchmark::DoNotOptimize(out.theta_rad.data());
  }
}
BENCHMARK(BM_Resample)->Arg(200)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
