// The rate table in Simbody: a platter on a Pin whose inboard frame is the spindle (ground
// turned by the axis tilt), its velocity prescribed by a custom Motion (the profile with its
// errors), its angle integrated by RungeKuttaMerson; the board's truth is the kinematics of
// the board's station and frame on the platter, in closed form per sample and held to
// Simbody's realize at every integrator step (docs/campaigns.md).
#include <Simbody.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sim/rate_table.hpp"
#include "hermite.hpp"
#include "rate_table_build.hpp"

namespace gyrorig::sim {

namespace {

using detail::build;
using detail::Table;

// The integrator's own steps, each ending exactly on every segment boundary so no step spans
// a jump of the jerk.
std::vector<Knot> knots(const Table& t, const TableProfile& p, double accuracy) {
  SimTK::State s = t.system.getDefaultState();
  SimTK::RungeKuttaMersonIntegrator integ(t.system);
  integ.setAccuracy(accuracy);
  integ.setReturnEveryInternalStep(true);
  integ.setAllowInterpolation(false);
  integ.setMaximumStepSize(0.05);
  integ.setFinalTime(p.end_s);
  integ.initialize(s);
  std::vector<Knot> out;
  auto record = [&] {
    const SimTK::State& st = integ.getState();
    t.system.realize(st, SimTK::Stage::Acceleration);
    const auto& body = t.matter.getMobilizedBody(t.platter);
    out.push_back({st.getTime(), body.getOneQ(st, 0), body.getOneU(st, 0), body.getOneUDot(st, 0)});
  };
  record();
  for (const TableSegment& seg : p.segments) {
    while (integ.getTime() < seg.t1_s) {
      const auto status = integ.stepTo(seg.t1_s);
      if (status == SimTK::Integrator::StartOfContinuousInterval) continue;
      record();
      if (status == SimTK::Integrator::EndOfSimulation) break;
    }
  }
  return out;
}

// The board's motion on the platter in closed form. The platter turns on a Pin about its
// inboard frame's z, so with R_GB = R_GF Rz(q) its angular velocity is u z and the board's
// centre P accelerates by udot z x P + u^2 z x (z x P), all in the platter's frame. One
// Simbody realize per sample cost about 5 us, 45 s of the 6-mounting campaign's 50 s; this
// costs a few dozen flops, and check_against_simbody holds it to Simbody's own kinematics.
struct BoardMotion {
  SimTK::Vec3 w_I, f_I;
};

BoardMotion board_motion(const Table& t, const SimTK::Rotation& R_GF, double q, double u,
                         double udot) {
  const SimTK::Vec3 z(0.0, 0.0, 1.0);
  const SimTK::Rotation R_GI = R_GF * SimTK::Rotation(q, SimTK::ZAxis) * t.R_PI;
  const SimTK::Vec3 a_P = udot * (z % t.station_P) + u * u * (z % (z % t.station_P));
  return {~t.R_PI * (u * z), ~t.R_PI * a_P - ~R_GI * t.gravity_G};
}

// States are read and set through the mobilizer (getOneQ, setOneQ) and never through
// State::updQ or getU: those inline accessors reach StateImpl, whose layout Simbody's headers
// change with NDEBUG, and their copies compiled here under NDEBUG replaced the library's own
// and crashed its realizeTopology.
BoardMotion simbody_motion(const Table& t, SimTK::State& s, double time, double q) {
  const auto& body = t.matter.getMobilizedBody(t.platter);
  s.setTime(time);
  body.setOneQ(s, 0, q);
  // The integrator applies the prescribed velocity itself; a state set by hand needs it.
  t.system.prescribe(s);
  t.system.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Rotation R_GI = body.getBodyRotation(s) * t.R_PI;
  const SimTK::Vec3 a_G = body.findStationAccelerationInGround(s, t.station_P);
  return {~R_GI * body.getBodyAngularVelocity(s), ~R_GI * (a_G - t.gravity_G)};
}

// The closed form against Simbody's realize at every knot (the integrator's steps, a few
// thousand a run): both are exact kinematics, so they agree to round-off, 1e-12 of the
// largest term; anything more is a model the closed form no longer describes.
void check_against_simbody(const Table& t, const SimTK::Rotation& R_GF, const TableProfile& p,
                           const TableRateError& e, const std::vector<Knot>& knots) {
  SimTK::State s = t.system.getDefaultState();
  for (const Knot& k : knots) {
    const BoardMotion a = simbody_motion(t, s, k.t, k.q);
    const BoardMotion b =
        board_motion(t, R_GF, k.q, table_rate_rad_s(p, e, k.t), table_accel_rad_s2(p, e, k.t));
    const double w_scale = 1.0 + a.w_I.norm(), f_scale = 1.0 + a.f_I.norm();
    if ((a.w_I - b.w_I).norm() > 1e-12 * w_scale || (a.f_I - b.f_I).norm() > 1e-12 * f_scale) {
      throw std::logic_error("rate table: the closed-form board motion left Simbody's at t = " +
                             std::to_string(k.t) + " s");
    }
  }
}

void push_sample(const Table& t, const SimTK::Rotation& R_GF, const TableProfile& p,
                 const TableRateError& e, double time, double q, TruthTrace& trace) {
  const double u = table_rate_rad_s(p, e, time), udot = table_accel_rad_s2(p, e, time);
  const BoardMotion m = board_motion(t, R_GF, q, u, udot);
  trace.t_s.push_back(time);
  trace.theta_rad.push_back(q);
  trace.omega_rad_s.push_back(u);
  trace.alpha_rad_s2.push_back(udot);
  trace.imu_w_I_rad_s.push_back({m.w_I[0], m.w_I[1], m.w_I[2]});
  trace.imu_f_I_m_s2.push_back({m.f_I[0], m.f_I[1], m.f_I[2]});
}

}  // namespace

TruthTrace simulate_rate_table(const RateTableSpec& spec, const RateTableRun& run) {
  if (!(run.internal_rate_Hz > 0.0) || !std::isfinite(run.internal_rate_Hz)) {
    throw std::invalid_argument("trial: internal_rate_Hz must be > 0");
  }
  if (!(run.integrator_accuracy > 0.0 && run.integrator_accuracy < 1.0)) {
    throw std::invalid_argument("trial: integrator_accuracy must be in (0, 1)");
  }
  const TableProfile profile = table_profile(spec);
  const TableRateError error = table_rate_error(spec, profile, run.seed);
  Table table;
  build(table, spec, profile, error, run.gravity_m_s2);
  const std::vector<Knot> k = knots(table, profile, run.integrator_accuracy);

  TruthTrace trace;
  trace.rate_Hz = run.internal_rate_Hz;
  trace.imu_on_pendulum = false;
  trace.release_t_s = profile.segments.front().t1_s;
  trace.stop_t_s = profile.segments.back().t0_s;
  const auto n = static_cast<std::size_t>(std::floor(profile.end_s * run.internal_rate_Hz)) + 1;
  trace.t_s.reserve(n);
  const auto& pin = table.matter.getMobilizedBody(table.platter);
  const SimTK::Rotation R_GF = pin.getDefaultInboardFrame().R();
  check_against_simbody(table, R_GF, profile, error, k);
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double time = static_cast<double>(i) / run.internal_rate_Hz;
    while (j + 2 < k.size() && k[j + 1].t <= time) ++j;
    push_sample(table, R_GF, profile, error, time, hermite5(k[j], k[j + 1], time).q, trace);
  }
  return trace;
}

}  // namespace gyrorig::sim
