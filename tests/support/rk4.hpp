#pragma once
// One classical Runge-Kutta step of theta'' = acc(theta, theta') for the tests' pendulums,
// which check the estimators against a swing integrated independently of Simbody.
namespace gyrorig::testing {

template <class Acc>
void rk4_step(double& theta, double& omega, double h, const Acc& acc) {
  const double k1t = omega, k1o = acc(theta, omega);
  const double k2t = omega + 0.5 * h * k1o, k2o = acc(theta + 0.5 * h * k1t, k2t);
  const double k3t = omega + 0.5 * h * k2o, k3o = acc(theta + 0.5 * h * k2t, k3t);
  const double k4t = omega + h * k3o, k4o = acc(theta + h * k3t, k4t);
  theta += h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
  omega += h / 6.0 * (k1o + 2.0 * k2o + 2.0 * k3o + k4o);
}

}  // namespace gyrorig::testing
