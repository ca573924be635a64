#pragma once
// The paper's linear model of the pendulum, theta'' + 2 omega_n zeta theta' + omega_n^2 theta
// = 0 about the rest angle, released from theta(0) = theta0 with theta'(0) = 0, and its
// closed-form (Laplace) solution: the approximation the nonlinear Simbody run is compared
// against (sim/), and the model the calibration fits to the turning points (calib/). The
// equation is linear, so the angles may be in radians or degrees as long as they agree.

namespace gyrorig::core {

struct PendulumState {
  double theta_rad;
  double omega_rad_s;
  double alpha_rad_s2;
};

class SecondOrderModel {
 public:
  // omega_n > 0 and zeta >= 0 (all of under-, critically and over-damped are solved);
  // throws InputError otherwise.
  SecondOrderModel(double omega_n_rad_s, double zeta, double theta0_rad, double rest_rad = 0.0);

  // t from the release; theta includes the rest angle.
  PendulumState at(double t_s) const;
  double theta_rad(double t_s) const { return at(t_s).theta_rad; }
  double omega_rad_s(double t_s) const { return at(t_s).omega_rad_s; }
  double alpha_rad_s2(double t_s) const { return at(t_s).alpha_rad_s2; }

  double omega_n_rad_s() const { return omega_n_; }
  double zeta() const { return zeta_; }
  bool underdamped() const { return zeta_ < 1.0; }
  // omega_n sqrt(1 - zeta^2); 0 when not underdamped.
  double damped_omega_rad_s() const;
  // 2 pi / damped omega; infinity when not underdamped.
  double damped_period_s() const;

 private:
  double omega_n_, zeta_, x0_, rest_;
};

}  // namespace gyrorig::core
