#pragma once
// Butterworth low-pass filters as cascades of first- and second-order sections, each
// discretised exactly for an input that is linear between samples (first-order hold), so a
// signal sampled at the internal rate is filtered as the continuous filter would filter it.
#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "gyrorig/sensors/suite_spec.hpp"

namespace gyrorig::sensors {

class LowPassFilter {
 public:
  // Throws core::InputError (prefixed by `path`) on an order outside 0..4, a corner <= 0, or a corner
  // at or above rate_Hz / 2.
  LowPassFilter(const FilterSpec& spec, double rate_Hz, const std::string& path = "lpf");

  const FilterSpec& spec() const { return spec_; }
  bool active() const { return !sections_.empty(); }

  // Filters x in place, sample k at time k / rate_Hz, starting from the steady state for
  // the constant input x[0] (the signal is taken as having been at x[0] before the record).
  void apply(Eigen::Ref<Eigen::VectorXd> x) const;

  // The continuous transfer function H(j 2 pi f) that apply() discretises.
  std::complex<double> response(double f_Hz) const;

 private:
  struct Section {
    int n = 0;              // 1 or 2 states
    double phi[2][2] = {};  // state transition over one step
    double g0[2] = {};      // input weight of u_k
    double g1[2] = {};      // weight of the input's change over the step, u_{k+1} - u_k
    // The output is the first state.
    double x_ss[2] = {};          // steady state per unit constant input
    double wc = 0.0, zeta = 0.0;  // continuous section: corner (rad/s) and damping
  };
  FilterSpec spec_;
  std::vector<Section> sections_;
};

}  // namespace gyrorig::sensors
