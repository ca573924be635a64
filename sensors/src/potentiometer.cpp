#include <algorithm>
#include <cmath>

#include "gyrorig/sensors/sensors.hpp"
#include "validation.hpp"

namespace gyrorig::sensors {

namespace {

// The linearity error's shape over the travel, x in [-1, 1] from one track end to the other:
// the Legendre polynomial P3 = (5 x^3 - 3 x) / 2. It is orthogonal to 1 and x (the best
// straight line over the whole travel is the nominal one) and peaks at +-1 at the track
// ends, where the wiper fraction is clamped to the track (within L / (0.5 + 6 L) of an end);
// near mid-travel it changes the slope by -3 L and bends it only a little.
double linearity_shape(double x) { return 0.5 * x * (5.0 * x * x - 3.0); }

}  // namespace

Potentiometer::Potentiometer(const PotentiometerSpec& pot, const OpAmpSpec& opamp, double rate_Hz)
    : pot_(pot), opamp_(opamp), rate_Hz_(rate_Hz), lpf_(opamp.lpf, rate_Hz, "opamp.lpf") {
  detail::validate_potentiometer(pot, opamp);
}

double Potentiometer::wiper_fraction(double theta_rad) const {
  const double shaft_deg = theta_rad * kDegPerRad + pot_.mounting_offset_deg;
  const double x = std::clamp(shaft_deg / (0.5 * pot_.electrical_travel_deg), -1.0, 1.0);
  return std::clamp(0.5 + 0.5 * x + 0.01 * pot_.linearity_pct * linearity_shape(x), 0.0, 1.0);
}

double Potentiometer::static_V(double theta_rad) const {
  const double wiper_V = pot_.supply_V * wiper_fraction(theta_rad);
  const double out = opamp_.output_offset_V + opamp_.gain * (wiper_V - opamp_.reference_V) +
                     (1.0 + opamp_.gain) * opamp_.input_offset_V;
  return std::clamp(out, opamp_.rail_low_V, opamp_.rail_high_V);
}

double Potentiometer::ideal_V(double theta_rad) const {
  const double u = 0.5 + theta_rad * kDegPerRad / pot_.electrical_travel_deg;
  return opamp_.output_offset_V + opamp_.gain * (pot_.supply_V * u - opamp_.reference_V);
}

AnalogOutput Potentiometer::measure(const Eigen::VectorXd& theta_rad, std::uint64_t seed,
                                    const std::string& name) const {
  const Eigen::Index n = theta_rad.size();
  Eigen::VectorXd wiper_noise = Eigen::VectorXd::Zero(n), input_noise = Eigen::VectorXd::Zero(n);
  {
    core::RandomStream s(seed, name, "wiper");
    add_white_noise(wiper_noise, pot_.wiper_noise_V_per_rtHz, rate_Hz_, s);
  }
  {
    core::RandomStream s(seed, name, "opamp_input");
    add_white_noise(input_noise, opamp_.input_noise_V_per_rtHz, rate_Hz_, s);
  }
  AnalogOutput out;
  out.V.resize(n);
  const double g = opamp_.gain, noise_gain = 1.0 + opamp_.gain;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double wiper_V = pot_.supply_V * wiper_fraction(theta_rad[k]) + wiper_noise[k];
    const double v = opamp_.output_offset_V + g * (wiper_V - opamp_.reference_V) +
                     noise_gain * (opamp_.input_offset_V + input_noise[k]);
    out.V[k] = std::clamp(v, opamp_.rail_low_V, opamp_.rail_high_V);
  }
  lpf_.apply(out.V);
  return out;
}

}  // namespace gyrorig::sensors
