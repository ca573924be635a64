// Sensor and logger synthesis for the default trial: the paper's IDG-300 suite (pot, two gyro
// outputs, three accelerometer axes) on 60 s of synthetic swing at the 2 kHz internal rate,
// logged at 200 Hz. Target: under 10 ms on one core (issue 3). The pieces are timed too.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>

#include "gyrorig/sensors/data_logger.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sensors/suite.hpp"

namespace {

using namespace gyrorig::sensors;

// A decaying swing from -40 deg, held 5 s first: theta, the board's rate and specific force.
MotionTruth swing(double seconds = 60.0, double rate_Hz = 2000.0) {
  const auto n = static_cast<Eigen::Index>(seconds * rate_Hz) + 1;
  MotionTruth m;
  m.rate_Hz = rate_Hz;
  m.release_t_s = 5.0;
  m.t_s = Eigen::VectorXd::LinSpaced(n, 0.0, static_cast<double>(n - 1)) / rate_Hz;
  m.theta_rad.resize(n);
  m.w_I_rad_s.resize(n, 3);
  m.f_I_m_s2.resize(n, 3);
  const Eigen::Matrix3d r_bi = rotation_xyz_deg({-90.0, 0.0, 180.0});
  for (Eigen::Index k = 0; k < n; ++k) {
    const double s = std::max(0.0, m.t_s[k] - m.release_t_s);
    const double e = std::exp(-s / 30.0), w = 4.78;
    const double th = -0.698 * e * std::cos(w * s),
                 thd = s > 0 ? 0.698 * e * w * std::sin(w * s) : 0;
    m.theta_rad[k] = th;
    m.w_I_rad_s.row(k) = (r_bi.transpose() * Eigen::Vector3d(0, 0, thd)).transpose();
    const Eigen::Vector3d f_b(0.3 * -w * w * th, 9.81 * std::cos(th) + 0.3 * thd * thd, 0.0);
    m.f_I_m_s2.row(k) = (r_bi.transpose() * f_b).transpose();
  }
  return m;
}

void BM_DefaultTrialSuite(benchmark::State& state) {
  const SuiteSpec spec = paper_suite("idg300");
  const MotionTruth m = swing();
  for (auto _ : state) {
    SuiteRecording r = record_suite(spec, m, 1);
    benchmark::DoNotOptimize(r.V.data());
  }
  state.SetLabel("pot + 2 gyro + 3 accel, 60 s at 2 kHz -> 200 Hz");
}
BENCHMARK(BM_DefaultTrialSuite)->Unit(benchmark::kMillisecond);

void BM_Gyro(benchmark::State& state) {
  const SuiteSpec spec = paper_suite("idg300");
  const MotionTruth m = swing();
  const RateGyro g(spec.board, 1, m.rate_Hz);
  for (auto _ : state) benchmark::DoNotOptimize(g.measure(m, 1).V.data());
}
BENCHMARK(BM_Gyro)->Unit(benchmark::kMillisecond);

void BM_Accelerometer(benchmark::State& state) {
  const SuiteSpec spec = paper_suite("idg300");
  const MotionTruth m = swing();
  const Accelerometer a(spec.board, 0, m.rate_Hz);
  for (auto _ : state) benchmark::DoNotOptimize(a.measure(m, 1).V.data());
}
BENCHMARK(BM_Accelerometer)->Unit(benchmark::kMillisecond);

void BM_Potentiometer(benchmark::State& state) {
  const SuiteSpec spec = paper_suite("idg300");
  const MotionTruth m = swing();
  const Potentiometer p(spec.potentiometer, spec.opamp, m.rate_Hz);
  for (auto _ : state) benchmark::DoNotOptimize(p.measure(m.theta_rad, 1).V.data());
}
BENCHMARK(BM_Potentiometer)->Unit(benchmark::kMillisecond);

void BM_LoggerChannel(benchmark::State& state) {
  const SuiteSpec spec = paper_suite("idg300");
  const MotionTruth m = swing();
  const DataLogger logger(spec.logger, m.rate_Hz);
  const Eigen::VectorXd v = m.theta_rad.array() + 1.5;
  for (auto _ : state) benchmark::DoNotOptimize(logger.record(v, 2, 12001).data());
}
BENCHMARK(BM_LoggerChannel)->Unit(benchmark::kMillisecond);

void BM_Normals(benchmark::State& state) {
  gyrorig::core::RandomStream s(1);
  Eigen::VectorXd x(120001);
  for (auto _ : state) {
    s.fill_normal(x, 1.0);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * x.size());
}
BENCHMARK(BM_Normals)->Unit(benchmark::kMillisecond);

void BM_PotStatic(benchmark::State& state) {
  const SuiteSpec spec = paper_suite("idg300");
  for (auto _ : state) benchmark::DoNotOptimize(record_pot_static(spec, 2000.0, 1).data());
  state.SetLabel("5 trials x 9 angles x 2 s");
}
BENCHMARK(BM_PotStatic)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
