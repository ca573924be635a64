// RigModel's public face and the trial: rest at the stopper, release, integrate with the
// integrator's own steps, stop rule, and the uniform truth grid (docs/physics.md).
#include "gyrorig/sim/rig_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gyrorig/core/units.hpp"
#include "hermite.hpp"
#include "rig_model_impl.hpp"
#include "trace_rows.hpp"

namespace gyrorig::sim {

namespace {

constexpr double kDeg = core::kRadPerDeg;

void check_trial(const TrialSpec& t) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("trial: " + what); };
  if (!(std::abs(t.release_deg) <= 170.0)) bad("release_deg must be within [-170, 170]");
  if (!(t.rest_s >= 0.0) || !std::isfinite(t.rest_s)) bad("rest_s must be >= 0");
  if (!(t.max_duration_s > 0.0) || !std::isfinite(t.max_duration_s)) {
    bad("max_duration_s must be > 0");
  }
  if (!(t.stop_amplitude_deg >= 0.0) || !std::isfinite(t.stop_amplitude_deg)) {
    bad("stop_amplitude_deg must be >= 0");
  }
  if (!(t.post_stop_s >= 0.0) || !std::isfinite(t.post_stop_s)) bad("post_stop_s must be >= 0");
  if (!(t.internal_rate_Hz > 0.0) || !std::isfinite(t.internal_rate_Hz)) {
    bad("internal_rate_Hz must be > 0");
  }
  if (!(t.integrator_accuracy > 0.0 && t.integrator_accuracy < 1.0)) {
    bad("integrator_accuracy must be in (0, 1)");
  }
}

// The swing's turning point inside [a, b], where u changes sign: Newton on the quintic's
// velocity from the secant guess, kept inside the interval.
double peak_time(const Knot& a, const Knot& b) {
  double t = a.t + (b.t - a.t) * a.u / (a.u - b.u);
  for (int i = 0; i < 8; ++i) {
    const Motion m = hermite5(a, b, t);
    if (m.a == 0.0) break;
    t = std::clamp(t - m.u / m.a, a.t, b.t);
  }
  return t;
}

// The trial in the pin's terms: angles in radians, times in recording time.
struct Swing {
  double release;     // held there until t0
  double rest_angle;  // the stop rule measures amplitudes about it
  double stop_amp;
  double post_stop_s;
  double t0;       // the release
  double t_final;  // the longest the trial runs: max_duration_s, then post_stop_s
  double t_end;    // t_final, until the stop rule pulls it in
};

Swing swing_of(const TrialSpec& trial, const RigConstants& c) {
  Swing w{};
  w.release = trial.release_deg * kDeg;
  w.rest_angle = c.rest_angle_deg * kDeg;
  w.stop_amp = trial.stop_amplitude_deg * kDeg;
  w.post_stop_s = trial.post_stop_s;
  w.t0 = trial.rest_s;
  w.t_final = w.t0 + trial.max_duration_s + trial.post_stop_s;
  w.t_end = w.t_final;
  return w;
}

// A sign change of u between two knots is a turning point: the stop rule looks at its
// amplitude, and only the first one below stop_amp counts.
void apply_stop_rule(const Knot& a, const Knot& b, Swing& w, TruthTrace& trace) {
  if (trace.stopped_by_amplitude || !(a.u * b.u < 0.0)) return;
  const double tp = peak_time(a, b);
  if (std::abs(hermite5(a, b, tp).q - w.rest_angle) < w.stop_amp) {
    trace.stopped_by_amplitude = true;
    trace.stop_t_s = tp;
    w.t_end = std::min(w.t_end, tp + w.post_stop_s);
  }
}

// Calls back once per whole percent, not once per step: a trial takes thousands of steps
// and the callback may print.
class PercentProgress {
 public:
  explicit PercentProgress(const ProgressFn& fn) : fn_(fn) {}

  void report(double done, double total) {
    if (!fn_) return;
    const int percent = static_cast<int>(100.0 * done / total);
    if (percent != last_percent_) {
      last_percent_ = percent;
      fn_(std::min(1.0, percent / 100.0));
    }
  }

 private:
  const ProgressFn& fn_;
  int last_percent_ = -1;
};

// The free swing from the release, one knot per integrator step, until w.t_end (which the
// stop rule may pull in on the way). The knots are what the grid interpolates.
std::vector<Knot> integrate(const RigModel::Impl& m, const TrialSpec& trial, Swing& w,
                            TruthTrace& trace, const ProgressFn& progress) {
  const SimTK::MobilizedBody& arm = m.arm();
  SimTK::State state = m.system.getDefaultState();
  state.setTime(w.t0);
  arm.setOneQ(state, 0, w.release);
  arm.setOneU(state, 0, 0.0);

  SimTK::RungeKuttaMersonIntegrator integ(m.system);
  integ.setAccuracy(trial.integrator_accuracy);
  integ.setReturnEveryInternalStep(true);
  // Every knot a true step: otherwise the last one, at the final time, is Simbody's own
  // low-order interpolation back from a step past it.
  integ.setAllowInterpolation(false);
  integ.initialize(state);

  auto knot_of = [&](const SimTK::State& s) {
    if (s.getSystemStage() < SimTK::Stage::Acceleration) m.system.realize(s);
    return Knot{s.getTime(), arm.getOneQ(s, 0), arm.getOneU(s, 0), arm.getOneUDot(s, 0)};
  };
  std::vector<Knot> knots;
  knots.reserve(static_cast<std::size_t>(64.0 * (w.t_final - w.t0)) + 16);
  knots.push_back(knot_of(integ.getState()));

  PercentProgress percent(progress);
  while (integ.getTime() < w.t_end) {
    const auto status = integ.stepTo(w.t_final);
    if (status == SimTK::Integrator::StartOfContinuousInterval) continue;
    if (status == SimTK::Integrator::EndOfSimulation && integ.getTime() < w.t_end) {
      throw std::runtime_error("simulate: the integrator stopped early: " +
                               integ.getTerminationReasonString(integ.getTerminationReason()));
    }
    knots.push_back(knot_of(integ.getState()));
    apply_stop_rule(knots[knots.size() - 2], knots.back(), w, trace);
    percent.report(integ.getTime() - w.t0, w.t_end - w.t0);
  }
  return knots;
}

// The uniform grid: held at the stopper before the release, the quintic Hermite through
// the integrator's steps after it.
void sample_grid(TruthTrace& trace, const std::vector<Knot>& knots, const Swing& w, double rate) {
  const auto n = static_cast<std::size_t>(std::floor(w.t_end * rate + 1e-9)) + 1;
  reserve_rows(trace, n);  // push_back touches each array once: first touches dominate
  std::size_t seg = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate;
    Motion q{w.release, 0.0, 0.0};
    if (t >= w.t0 && knots.size() == 1) {
      q = {knots[0].q, knots[0].u, knots[0].a};
    } else if (t >= w.t0) {
      while (seg + 2 < knots.size() && knots[seg + 1].t <= t) ++seg;
      q = hermite5(knots[seg], knots[seg + 1], t);
    }
    push_row(trace, t, q);
  }
}

}  // namespace

RigModel::RigModel(const RigSpec& spec, double stopper_deg)
    : impl_(std::make_unique<Impl>(spec, stopper_deg)) {}
RigModel::~RigModel() = default;
RigModel::RigModel(RigModel&&) noexcept = default;
RigModel& RigModel::operator=(RigModel&&) noexcept = default;

const RigSpec& RigModel::spec() const { return impl_->spec; }
const RigConstants& RigModel::constants() const { return impl_->constants; }
const ImuGeometry& RigModel::imu_geometry() const { return impl_->imu; }

TruthTrace RigModel::simulate(const TrialSpec& trial, const ProgressFn& progress) const {
  check_trial(trial);
  // Simbody 3.7's GeneralForceSubsystem keeps one force-calculation task per System, so two
  // threads realizing Dynamics on one System race (results differ, or it throws). Each run
  // therefore builds its own copy of the system from the spec: 0.2 ms, and bit-identical.
  const Impl m(impl_->spec, impl_->stopper_deg);
  Swing swing = swing_of(trial, m.constants);

  TruthTrace trace;
  trace.rate_Hz = trial.internal_rate_Hz;
  trace.release_t_s = swing.t0;
  trace.stop_t_s = swing.t0 + trial.max_duration_s;
  trace.imu_geometry = m.imu;
  // Released within the stop amplitude of rest: no turning point to wait for.
  if (std::abs(swing.release - swing.rest_angle) < swing.stop_amp) {
    trace.stop_t_s = swing.t0;
    trace.stopped_by_amplitude = true;
    swing.t_end = swing.t0 + trial.post_stop_s;
  }

  const std::vector<Knot> knots = integrate(m, trial, swing, trace, progress);
  sample_grid(trace, knots, swing, trial.internal_rate_Hz);
  if (progress) progress(1.0);
  return trace;
}

}  // namespace gyrorig::sim
