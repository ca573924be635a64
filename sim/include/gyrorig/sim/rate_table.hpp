#pragma once
// The rate table's commanded profile, its rate errors and the Simbody run that turns them into
// the board's truth (docs/campaigns.md). Plain C++17; Simbody stays inside sim/.
#include <vector>

#include "gyrorig/sim/rate_table_spec.hpp"
#include "gyrorig/sim/truth_trace.hpp"

namespace gyrorig::sim {

// A piece of the commanded rate: a raised-cosine ramp from from_dps to to_dps, or a hold
// (from_dps == to_dps). `move` numbers the moves the position loop closes on (one in rate
// mode, two in position mode: out and back).
struct TableSegment {
  double t0_s = 0.0, t1_s = 0.0;
  double from_dps = 0.0, to_dps = 0.0;
  double angle0_deg = 0.0;  // the commanded angle at t0_s
  int move = 0;
};

// A step's stable window: its dwell with the ramp and settle_s excluded at each end.
struct StepWindow {
  double rate_dps = 0.0;
  double t0_s = 0.0, t1_s = 0.0;
};

// Position mode: a move of whole turns between two rests (both rests excluded).
struct TurnMove {
  double t0_s = 0.0, t1_s = 0.0;
  double angle_deg = 0.0;  // 360 turns, with the move's sign
};

struct TableProfile {
  std::vector<TableSegment> segments;  // contiguous from 0 to end_s, rests included
  std::vector<StepWindow> windows;     // rate mode
  std::vector<TurnMove> moves;         // position mode
  double end_s = 0.0;
  // The commanded rate, its derivative and its integral from 0 (closed forms).
  double rate_dps(double t_s) const;
  double accel_dps2(double t_s) const;
  double angle_deg(double t_s) const;
  const TableSegment& segment_at(double t_s) const;
};

// Builds the commanded profile. Throws std::invalid_argument naming the step and key for a
// profile that cannot be run or estimated (no steps and no turns, both, a dwell no longer
// than its two settle margins, turns too short for their ramps, a non-finite value).
TableProfile table_profile(const RateTableSpec& spec);

// The table's relative rate error e(t): the actual rate is the commanded one times
// (1 + e(t) - gain[move]); gain[move] is zero in rate mode and, in position mode, what makes
// each move end on its whole turns (the table's encoder closes the loop on position).
struct TableRateError {
  struct Tone {
    double amplitude = 0.0;  // relative
    double omega_rad_s = 0.0;
    double phase_rad = 0.0;
  };
  std::vector<Tone> tones;  // the slow random stability tones, then the ripple
  std::vector<double> gain;
  double value(double t_s) const;
  double dot(double t_s) const;
};

TableRateError table_rate_error(const RateTableSpec& spec, const TableProfile& profile,
                                std::uint64_t seed);

// The actual table rate and acceleration (rad/s, rad/s²) at t: the profile with its errors.
double table_rate_rad_s(const TableProfile& p, const TableRateError& e, double t_s);
double table_accel_rad_s2(const TableProfile& p, const TableRateError& e, double t_s);

// Runs the table in Simbody (a Pin on a tilted ground frame with its velocity prescribed,
// the angle integrated) and samples the board's truth on the uniform grid: theta_rad is the
// table angle, imu_* the board's rate and specific force in its own frame. release_t_s is
// the first move's start, stop_t_s the last move's end. Throws std::invalid_argument as
// table_profile does.
TruthTrace simulate_rate_table(const RateTableSpec& spec, const RateTableRun& run);

// The board's frame in the platter's (row-major, columns the board's axes): the sensitive
// axis along the platter's normal, then the wobble about the platter's radial x.
std::array<double, 9> table_board_rotation(const RateTableSpec& spec);

}  // namespace gyrorig::sim
