#pragma once
// One gyro's least-squares Kc against every reference the recording has (the pot, the
// encoder), combined into one with the full covariance, and each pair's agreement judged.
//
// Each reference's Kc comes from the same gyro samples over the same swing, so its
// uncertainty has two parts: a shared one (the gyro's noise and wander, the bend, the output
// filter's correction, the clock, the delay: the same draw in every reference's Kc) and the
// reference's own (its noise, its ADC step or count, its scale, its eccentricity: independent
// between references). The draw two references truly share is at most the smaller of their
// shared parts; the larger one's excess (a wander line that was partly the pot's own) is
// counted as its own. So S_ij = min(s_i, s_j)^2 + delta_ij o_i^2, which never lets the fit
// subtract one reference from another (two references' weights are never negative), and the
// generalized least-squares mean (JCGM 100's correlated inputs; Cox, Metrologia 39 (2002)
// 589, procedure A with correlations) weights each Kc by S^-1 1. The shared part never
// averages down: a better reference removes the reference's own part, not the gyro's.
//
// Two references disagree when the difference of their Kc, with u(d)^2 = s_a^2 + s_b^2 -
// 2 min(s_a, s_b)^2 + o_a^2 + o_b^2 (the common draw cancels), lies beyond twice its standard
// uncertainty: the normalized error E_n = d / (2 u(d)) of ISO 13528 with |E_n| > 1. A
// disagreement is a finding (a pot's
// protractor slope off, an encoder's stated lines wrong), never averaged away silently.
// docs/calibrate.md, "Every reference at once".
#include <Eigen/Core>
#include <string>
#include <vector>

#include "gyrorig/calib/estimate.hpp"
#include "gyrorig/calib/uncertainty_budget.hpp"

namespace gyrorig::calib {

struct ReferenceScale {
  std::string reference;            // "potentiometer", "encoder"
  double kc_V_per_dps = 0.0;        // the least-squares Kc against it
  double u_shared_V_per_dps = 0.0;  // the gyro's part, the same draw on every reference
  double u_own_V_per_dps = 0.0;     // the reference's own part
  double dof = 0.0;                 // the budget's effective degrees of freedom
};

// The budget's lines split into the two parts, in quadrature. Throws std::logic_error for a
// line this split does not know (a new budget line must say which part it is).
ReferenceScale reference_scale(std::string reference, const UncertaintyBudget& budget);

struct ReferenceAgreement {
  std::string reference_a, reference_b;
  double difference_V_per_dps = 0.0;    // Kc_a - Kc_b
  double u_difference_V_per_dps = 0.0;  // the common draw cancels: see above
  double normalized_error = 0.0;        // E_n = difference / (2 u)
  bool disagree = false;                // |E_n| > 1
};

struct CombinedScale {
  // The GLS mean with its standard uncertainty sqrt(1 / (1' S^-1 1)), its interval
  // +- t95(dof) u with dof the smallest of the references' (conservative: Welch-Satterthwaite
  // over correlated parts has no closed form).
  Estimate kc_V_per_dps;
  std::vector<ReferenceScale> references;     // the inputs, in order
  std::vector<double> weights;                // S^-1 1 / (1' S^-1 1): they sum to 1
  Eigen::MatrixXd covariance_V2_per_dps2;     // S, in the order of references
  double chi_square = 0.0;                    // r' S^-1 r of the residuals r = Kc_i - mean
  int chi_square_dof = 0;                     // references - 1
  double p_value = 1.0;                       // P(chi2 >= chi_square) under agreement
  std::vector<ReferenceAgreement> agreement;  // every pair, in order
  bool consistent = true;                     // no pair disagrees
  // Not empty when no combination was formed (then every number but the references is unset),
  // saying why: a Kc or uncertainty that is not a finite number, Kc of opposite signs (an
  // encoder wired to count the other way), or a reference whose own part is zero (no noise,
  // step or scale uncertainty: a synthetic recording), which leaves S singular.
  std::string absent_reason;
};

// Throws core::InputError for fewer than two references, a negative uncertainty or a dof not
// above 0 (what no budget gives); what a recording can bring is an absent_reason.
CombinedScale combine_references(const std::vector<ReferenceScale>& scales);

}  // namespace gyrorig::calib
