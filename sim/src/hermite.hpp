#pragma once
// Quintic Hermite interpolation of a trajectory known by position, velocity and acceleration
// at both ends of an interval (docs/physics.md, "Interpolation"). It reproduces all three
// exactly at the ends, is C2 across knots, and its error is O(h^6) in position.

namespace gyrorig::sim {

struct Knot {
  double t;  // time
  double q;  // position
  double u;  // velocity
  double a;  // acceleration
};

struct Motion {
  double q, u, a;
};

// Evaluates the quintic through a and b at t (normally a.t <= t <= b.t; it extrapolates
// smoothly otherwise).
Motion hermite5(const Knot& a, const Knot& b, double t);

}  // namespace gyrorig::sim
