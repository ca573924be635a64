#include "reference_signals.hpp"

#include "gyrorig/calib/derivative.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {

PotFit pot_calibration(const CalibrationInput& in, const CalibrationOptions& opt) {
  PotFit pot;
  if (in.pot_static) {
    pot = fit_pot_static(*in.pot_static, opt.pot_order);
  } else if (in.pot_given) {
    pot = *in.pot_given;
  } else {
    throw core::InputError("no potentiometer calibration: give a static table or slope and offset");
  }
  if (in.pot_V.maxCoeff() - in.pot_V.minCoeff() <= 0.0) {
    throw core::InputError(
        "the pot signal is constant over the whole recording: the pendulum never "
        "moved, or the pot column is not the potentiometer");
  }
  return pot;
}

ReferenceSignals reference_signals(const CalibrationInput& in, const CalibrationOptions& opt,
                                   double fs) {
  ReferenceSignals ref;
  ref.pot = pot_calibration(in, opt);
  ref.angle_deg = pot_angles_deg(ref.pot, in.pot_V);
  ref.zplp = design_zplp(fs, opt.cutoff_Hz, opt.stop_Hz, opt.attenuation_dB);
  const Eigen::VectorXd omega_raw = differentiate(ref.angle_deg, fs);
  ref.omega_dps = zero_phase_filter(ref.zplp, omega_raw);
  ref.angle_filtered_deg = zero_phase_filter(ref.zplp, ref.angle_deg);
  ref.kernel_half = ref.zplp.taps - 1;
  return ref;
}

}  // namespace gyrorig::calib
