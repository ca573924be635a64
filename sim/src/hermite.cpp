#include "hermite.hpp"

namespace gyrorig::sim {

Motion hermite5(const Knot& a, const Knot& b, double t) {
  const double h = b.t - a.t;
  const double s = (t - a.t) / h;
  // In s in [0, 1] the quintic is q0 + v0 s + a0 s^2 / 2 + c3 s^3 + c4 s^4 + c5 s^5 with
  // v = h u and acc = h^2 a scaled to s; c3..c5 make q, v, acc match at s = 1.
  const double q0 = a.q, v0 = h * a.u, a0 = h * h * a.a;
  const double q1 = b.q, v1 = h * b.u, a1 = h * h * b.a;
  const double dq = q1 - q0;
  const double c3 = 10.0 * dq - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
  const double c4 = -15.0 * dq + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
  const double c5 = 6.0 * dq - 3.0 * (v0 + v1) - 0.5 * (a0 - a1);
  const double q = q0 + s * (v0 + s * (0.5 * a0 + s * (c3 + s * (c4 + s * c5))));
  const double v = v0 + s * (a0 + s * (3.0 * c3 + s * (4.0 * c4 + s * 5.0 * c5)));
  const double acc = a0 + s * (6.0 * c3 + s * (12.0 * c4 + s * 20.0 * c5));
  return {q, v / h, acc / (h * h)};
}

}  // namespace gyrorig::sim
