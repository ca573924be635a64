#pragma once
// Synthetic recordings for the calib tests: the paper's linear pendulum in closed form, a
// gyro V = Kc * omega(t - delay) + ZB + noise and a pot V = a * theta + b + noise, both
// quantized by a 12-bit 3.3 V logger, and a five-trial static pot table. Every number here is
// assumed (plausible for the paper's rig), since the tests only need known truth.
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::calib::test {

struct SyntheticGyro {
  std::string name = "board_gyro_y";
  double kc_V_per_dps = 0.0019;
  double zb_V = 1.52;
  double noise_V = 1.0e-3;           // white, per sample
  double delay_s = 0.0;              // gyro lag behind the true rate
  double lpf_tau_s = 0.0;            // a first-order output filter's time constant (0: none)
  double cubic_V_per_dps3 = 0.0;     // scale nonlinearity: V += c omega^3
  double swing_bias_V = 0.0;         // extra bias while swinging (a g-sensitive gyro)
  double bias_walk_V_per_rts = 0.0;  // the bias as a random walk (a rate random walk), from 0
  GyroDatasheet sheet{"IDG-300", 0.002, 10.0, 1.5, 500.0};
};

struct SyntheticSpec {
  double fs_Hz = 200.0;
  double duration_s = 60.0;
  double release_t_s = 5.0;
  double rest_end_s = 4.9;
  double theta0_deg = -40.0;
  double theta_eq_deg = 0.7;
  double zeta = 0.01;
  double omega_n_rad_s = 4.4;
  double pot_slope_V_per_deg = 0.011;
  double pot_offset_V = 1.65;
  double pot_noise_V = 0.4e-3;
  double static_trial_noise_V = 2.0e-3;  // repeatability of one static hold
  double lsb_V = 3.3 / 4096.0;
  std::vector<SyntheticGyro> gyros{SyntheticGyro{}};
};

struct Synthetic {
  CalibrationInput input;
  Eigen::VectorXd theta_deg, omega_dps;  // truth
};

inline double quantize(double v, double lsb) { return lsb > 0.0 ? std::round(v / lsb) * lsb : v; }

// The released-from-rest response theta(t) and its derivative, deg and deg/s.
inline void damped_sine(const SyntheticSpec& s, double t, double& theta, double& omega) {
  const double tau = t - s.release_t_s;
  const double A = s.theta0_deg - s.theta_eq_deg;
  if (tau <= 0.0) {
    theta = s.theta0_deg;
    omega = 0.0;
    return;
  }
  const double sigma = s.zeta * s.omega_n_rad_s;
  const double wd = s.omega_n_rad_s * std::sqrt(1.0 - s.zeta * s.zeta);
  const double e = std::exp(-sigma * tau);
  theta = s.theta_eq_deg + A * e * (std::cos(wd * tau) + sigma / wd * std::sin(wd * tau));
  omega = -A * s.omega_n_rad_s * s.omega_n_rad_s / wd * e * std::sin(wd * tau);
}

inline PotStaticTable static_table(const SyntheticSpec& s, Rng& rng) {
  PotStaticTable t;
  for (int trial = 1; trial <= 5; ++trial) {
    for (int a = -40; a <= 40; a += 10) {
      t.trial.push_back(trial);
      t.angle_deg.push_back(a);
      t.pot_V.push_back(s.pot_slope_V_per_deg * a + s.pot_offset_V +
                        s.static_trial_noise_V * rng.normal());
      t.pot_std_V.push_back(s.pot_noise_V);
    }
  }
  return t;
}

// The rate through a first-order filter 1 / (1 + tau s), in closed form: the damped sine is
// Im(K e^(p t)) with p = -sigma + j wd, so the output is Im(K H(p) e^(p t)) plus the filter's
// own decay that starts it from rest at the release.
inline double filtered_omega(const SyntheticSpec& s, double t, double tau_s) {
  double theta, omega;
  damped_sine(s, t, theta, omega);
  const double u = t - s.release_t_s;
  if (tau_s == 0.0 || u <= 0.0) return omega;
  const double sigma = s.zeta * s.omega_n_rad_s;
  const double wd = s.omega_n_rad_s * std::sqrt(1.0 - s.zeta * s.zeta);
  const std::complex<double> p(-sigma, wd);
  const double K = -(s.theta0_deg - s.theta_eq_deg) * s.omega_n_rad_s * s.omega_n_rad_s / wd;
  const std::complex<double> KH = K / (1.0 + tau_s * p);
  return std::imag(KH * std::exp(p * u)) - std::imag(KH) * std::exp(-u / tau_s);
}

// Noise and the static table from `seed`; the motion is the same for every seed.
inline Synthetic make_synthetic(const SyntheticSpec& s, std::uint64_t seed) {
  Rng rng(seed * 7919 + 17);
  Synthetic out;
  const auto n = static_cast<Eigen::Index>(std::llround(s.duration_s * s.fs_Hz));
  auto& in = out.input;
  in.t_s.resize(n);
  in.pot_V.resize(n);
  out.theta_deg.resize(n);
  out.omega_dps.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / s.fs_Hz;
    in.t_s(i) = t;
    damped_sine(s, t, out.theta_deg(i), out.omega_dps(i));
    in.pot_V(i) = quantize(
        s.pot_slope_V_per_deg * out.theta_deg(i) + s.pot_offset_V + s.pot_noise_V * rng.normal(),
        s.lsb_V);
  }
  for (const auto& g : s.gyros) {
    GyroSignal sig;
    sig.name = g.name;
    sig.datasheet = g.sheet;
    sig.V.resize(n);
    double walk_V = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double om = filtered_omega(s, in.t_s(i) - g.delay_s, g.lpf_tau_s);
      // Drawn only when asked for, so that every other spec's noise stays what it was.
      if (g.bias_walk_V_per_rts > 0.0)
        walk_V += g.bias_walk_V_per_rts / std::sqrt(s.fs_Hz) * rng.normal();
      const double bias = walk_V + (in.t_s(i) >= s.release_t_s ? g.swing_bias_V : 0.0);
      sig.V(i) = quantize(g.kc_V_per_dps * om + g.cubic_V_per_dps3 * om * om * om + g.zb_V + bias +
                              g.noise_V * rng.normal(),
                          s.lsb_V);
    }
    in.gyros.push_back(std::move(sig));
  }
  in.rest_periods = {TimeWindow{0.0, s.rest_end_s, "held at the stopper"}};
  in.release_t_s = s.release_t_s;
  in.pot_lsb_V = s.lsb_V;
  in.gyro_lsb_V = s.lsb_V;
  in.pot_static = static_table(s, rng);
  return out;
}

}  // namespace gyrorig::calib::test
