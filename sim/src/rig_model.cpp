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

// The stop rule at a turning point at time tp, angle q: only the first one closer than stop_amp
// to rest counts.
void stop_at_turning_point(double tp, double q, Swing& w, TruthTrace& trace) {
  if (trace.stopped_by_amplitude || !(std::abs(q - w.rest_angle) < w.stop_amp)) return;
  trace.stopped_by_amplitude = true;
  trace.stop_t_s = tp;
  w.t_end = std::min(w.t_end, tp + w.post_stop_s);
}

// Without Coulomb friction a sign change of u between two knots is a turning point.
void apply_stop_rule(const Knot& a, const Knot& b, Swing& w, TruthTrace& trace) {
  if (trace.stopped_by_amplitude || !(a.u * b.u < 0.0)) return;
  const double tp = peak_time(a, b);
  stop_at_turning_point(tp, hermite5(a, b, tp).q, w, trace);
}

// Where the slip in direction `slip` ends inside (a.t, b.t]: u * slip > 0 at the start
// (or u = 0 there, the phase's own start), <= 0 at b. Bisection on the quintic, not Newton:
// a phase that reverses within its first step has u = 0 at a, where Newton stalls.
double reversal_time(const Knot& a, const Knot& b, int slip) {
  double lo = a.t, hi = b.t;
  for (int i = 0; i < 64 && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (hermite5(a, b, mid).u * slip > 0.0 ? lo : hi) = mid;
  }
  return hi;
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

// One trial's integration: the knots so far and what the stop rule has made of them, and the
// one integrator every slip phase restarts.
struct Run {
  Run(const RigModel::Impl& model, double accuracy, Swing& swing, TruthTrace& truth,
      const ProgressFn& progress)
      : m(model), w(swing), trace(truth), percent(progress), integ(model.system) {
    integ.setAccuracy(accuracy);
    integ.setReturnEveryInternalStep(true);
    // Every knot a true step: otherwise the last one, at the final time, is Simbody's own
    // low-order interpolation back from a step past it.
    integ.setAllowInterpolation(false);
  }

  const RigModel::Impl& m;
  Swing& w;
  TruthTrace& trace;
  PercentProgress percent;
  std::vector<Knot> knots;
  double step_hint_s = 0.0;  // the last phase's last step, to start the next one with
  SimTK::RungeKuttaMersonIntegrator integ;

  Knot knot_of(const SimTK::State& s) const {
    m.system.realize(s, SimTK::Stage::Acceleration);
    const SimTK::MobilizedBody& arm = m.arm();
    return Knot{s.getTime(), arm.getOneQ(s, 0), arm.getOneU(s, 0), arm.getOneUDot(s, 0)};
  }

  // (Re)starts the integrator at `state`, as a fresh one would start. Once it has run,
  // `state` is its own advanced state, which Simbody's State assignment leaves alone (a
  // self-assignment): each phase's start then copies no State, only the first does.
  void start(const SimTK::State& state) {
    if (step_hint_s > 0.0) integ.setInitialStepSize(step_hint_s);
    integ.initialize(state);
  }
};

// Integrates from the integrator's state, one knot per integrator step, until w.t_end (which
// the stop rule may pull in on the way). With the Coulomb direction held at `slip` (+1 or -1)
// it stops early where the arm reverses against it: that turning point becomes the last knot
// (the slip's own side of it: its acceleration), the integrator's advanced state is set to it
// with u = 0 exactly, and the result is true. The knot past the reversal is dropped: it lies
// on the continuation of this phase's torque, not on the motion.
bool integrate_phase(Run& run, int slip) {
  SimTK::RungeKuttaMersonIntegrator& integ = run.integ;
  Swing& w = run.w;
  while (integ.getTime() < w.t_end) {
    const auto status = integ.stepTo(w.t_final);
    if (status == SimTK::Integrator::StartOfContinuousInterval) continue;
    if (status == SimTK::Integrator::EndOfSimulation && integ.getTime() < w.t_end) {
      throw std::runtime_error("simulate: the integrator stopped early: " +
                               integ.getTerminationReasonString(integ.getTerminationReason()));
    }
    const Knot b = run.knot_of(integ.getState());
    if (slip != 0 && !(b.u * slip > 0.0)) {
      const Knot a = run.knots.back();
      const double tp = reversal_time(a, b, slip);
      const Motion p = hermite5(a, b, tp);
      run.knots.push_back({tp, p.q, 0.0, p.a});
      stop_at_turning_point(tp, p.q, w, run.trace);
      run.step_hint_s = integ.getPreviousStepSizeTaken();
      // No interpolation: the state returned is the advanced one.
      SimTK::State& state = integ.updAdvancedState();
      state.setTime(tp);
      run.m.arm().setOneQ(state, 0, p.q);
      run.m.arm().setOneU(state, 0, 0.0);
      return true;
    }
    run.knots.push_back(b);
    apply_stop_rule(run.knots[run.knots.size() - 2], b, w, run.trace);
    run.percent.report(integ.getTime() - w.t0, w.t_end - w.t0);
  }
  return false;
}

// At rest (u = 0): the direction the arm would break away in, that of its acceleration with
// no friction (gravity's: viscous and air drag vanish at rest), or 0 if it has none.
int free_direction(const RigModel::Impl& m, SimTK::State& state) {
  m.coulomb->hold(state, 0);
  m.system.realize(state, SimTK::Stage::Acceleration);
  const double free = m.arm().getOneUDot(state, 0);
  if (free == 0.0) return 0;
  return free > 0.0 ? 1 : -1;
}

// The arm has stuck at `state`: nothing changes any more (the system is autonomous), so the
// swing is over. It holds there to the end, and the trial stops, post_stop_s later.
void hold(Run& run, const SimTK::State& state) {
  const double t = state.getTime(), q = run.m.arm().getOneQ(state, 0);
  run.knots.push_back({t, q, 0.0, 0.0});
  if (!run.trace.stopped_by_amplitude) {
    run.trace.stopped_by_amplitude = true;
    run.trace.stop_t_s = t;
    run.w.t_end = std::min(run.w.t_end, t + run.w.post_stop_s);
  }
  if (run.w.t_end > t) run.knots.push_back({run.w.t_end, q, 0.0, 0.0});
}

// The free swing from the release until w.t_end. With Coulomb friction it runs as slip phases
// from one turning point to the next (stick/slip, docs/physics.md), each restarting the
// integrator as a fresh one would, until the arm sticks or the trial ends. The knots are what
// the grid interpolates; at each turning point there are two, one for each side's
// acceleration.
std::vector<Knot> integrate(const RigModel::Impl& m, const TrialSpec& trial, Swing& w,
                            TruthTrace& trace, const ProgressFn& progress) {
  SimTK::State initial = m.system.getDefaultState();
  initial.setTime(w.t0);
  m.arm().setOneQ(initial, 0, w.release);
  m.arm().setOneU(initial, 0, 0.0);
  Run run(m, trial.integrator_accuracy, w, trace, progress);
  run.knots.reserve(static_cast<std::size_t>(64.0 * (w.t_final - w.t0)) + 16);
  if (!m.coulomb) {
    run.knots.push_back(run.knot_of(initial));
    run.start(initial);
    integrate_phase(run, 0);
    return std::move(run.knots);
  }
  // The state each phase starts from: the initial one, then the integrator's own.
  SimTK::State* state = &initial;
  for (bool turned = true; turned && state->getTime() < w.t_end;) {
    const int slip = free_direction(m, *state);
    // Static friction holds up to T_c, so the arm slips only if its acceleration with the
    // friction opposing that direction still points along it. Starting the integrator
    // realizes that acceleration (the phase's first), so it is read there, not realized twice.
    if (slip != 0) {
      m.coulomb->hold(*state, slip);
      run.start(*state);
      state = &run.integ.updAdvancedState();
    }
    if (slip == 0 || !(m.arm().getOneUDot(*state, 0) * slip > 0.0)) {
      hold(run, *state);
      break;
    }
    run.knots.push_back(run.knot_of(*state));
    turned = integrate_phase(run, slip);
  }
  return std::move(run.knots);
}

// The uniform grid: held at the stopper before the release, the quintic Hermite through
// the integrator's steps after it (at a turning point, the segment on the sample's side).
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
      const Knot &a = knots[seg], &b = knots[seg + 1];
      // The two knots of a turning point share a time: at the trace's end, b is the last.
      q = b.t > a.t ? hermite5(a, b, t) : Motion{b.q, b.u, b.a};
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
