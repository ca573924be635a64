#include "gyrorig/calib/reference_combination.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "gyrorig/calib/distributions.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {

namespace {

// The budget's lines by whose draw they are. Own: what the reference's angle brings (its
// noise and step reach Kc through the reference's own rate; its scale and eccentricity are
// its disc's or its static table's). Shared: what the gyro's samples bring over the swing both
// references see, and the corrections and clock every reference's Kc carries alike. The
// wander and bend lines are bootstrap draws that also hold what the reference's own noise did
// (the pot's pass carries seven times the encoder's on the encoder scene); the covariance's
// min(s_i, s_j) counts a pass's excess over the other's as its own.
constexpr std::array<const char*, 4> kOwn = {"reference_noise", "reference_quantisation",
                                             "reference_scale", "eccentricity"};
constexpr std::array<const char*, 9> kShared = {"gyro_noise",
                                                "gyro_quantisation",
                                                "gyro_noise_wander",
                                                "bandwidth_correction",
                                                "bend",
                                                "clock",
                                                "clock_fit",
                                                "delay",
                                                "level"};

bool listed(const auto& names, const std::string& source) {
  return std::find(names.begin(), names.end(), source) != names.end();
}

void check_scale(const ReferenceScale& r) {
  if (r.u_shared_V_per_dps < 0.0 || r.u_own_V_per_dps < 0.0) {
    throw core::InputError("combine_references: " + r.reference +
                           "'s uncertainties must not be negative");
  }
  if (!(r.dof > 0.0)) {
    throw core::InputError("combine_references: " + r.reference + "'s dof must be above 0");
  }
}

// Why a recording's references cannot be combined, or "": what a real recording can bring
// (an encoder wired to count the other way, a fit that gave no number), said, not thrown, so
// the rest of the calibration stands.
std::string absent_reason(const std::vector<ReferenceScale>& scales) {
  for (const auto& r : scales) {
    if (!std::isfinite(r.kc_V_per_dps) || r.kc_V_per_dps == 0.0 ||
        !std::isfinite(r.u_shared_V_per_dps) || !std::isfinite(r.u_own_V_per_dps)) {
      return "the " + r.reference + "'s Kc or its uncertainty is not a finite number";
    }
  }
  for (const auto& r : scales) {
    if ((r.kc_V_per_dps > 0.0) != (scales.front().kc_V_per_dps > 0.0)) {
      return "the " + r.reference + "'s Kc has the other sign from the " +
             scales.front().reference +
             "'s: it counts the other way (its wiring), so the two are not combined; each Kc "
             "is reported with its own sign";
    }
  }
  for (const auto& r : scales) {
    if (r.u_own_V_per_dps == 0.0) {
      return "the " + r.reference +
             "'s budget has no part of its own (no noise, step or scale uncertainty): nothing "
             "to weigh it by";
    }
  }
  return "";
}

ReferenceAgreement agreement_of(const ReferenceScale& a, const ReferenceScale& b) {
  ReferenceAgreement g;
  g.reference_a = a.reference;
  g.reference_b = b.reference;
  g.difference_V_per_dps = a.kc_V_per_dps - b.kc_V_per_dps;
  const double sa = a.u_shared_V_per_dps, sb = b.u_shared_V_per_dps, m = std::min(sa, sb);
  g.u_difference_V_per_dps =
      std::sqrt(sa * sa + sb * sb - 2.0 * m * m + a.u_own_V_per_dps * a.u_own_V_per_dps +
                b.u_own_V_per_dps * b.u_own_V_per_dps);
  g.normalized_error = g.difference_V_per_dps / (2.0 * g.u_difference_V_per_dps);
  g.disagree = std::abs(g.normalized_error) > 1.0;
  return g;
}

}  // namespace

ReferenceScale reference_scale(std::string reference, const UncertaintyBudget& budget) {
  ReferenceScale r;
  r.reference = std::move(reference);
  r.kc_V_per_dps = budget.kc_V_per_dps;
  r.dof = budget.dof_effective;
  double shared2 = 0.0, own2 = 0.0;
  for (const BudgetLine& l : budget.lines) {
    const double c2 = l.contribution_V_per_dps * l.contribution_V_per_dps;
    if (listed(kOwn, l.source)) {
      own2 += c2;
    } else if (listed(kShared, l.source)) {
      shared2 += c2;
    } else {
      throw std::logic_error("reference_scale: the budget line '" + l.source +
                             "' is neither the reference's own nor shared");
    }
  }
  r.u_shared_V_per_dps = std::sqrt(shared2);
  r.u_own_V_per_dps = std::sqrt(own2);
  return r;
}

CombinedScale combine_references(const std::vector<ReferenceScale>& scales) {
  if (scales.size() < 2) throw core::InputError("combine_references: give two references or more");
  for (const auto& r : scales) check_scale(r);
  CombinedScale out;
  out.references = scales;
  out.absent_reason = absent_reason(scales);
  if (!out.absent_reason.empty()) return out;
  const auto n = static_cast<Eigen::Index>(scales.size());
  Eigen::VectorXd kc(n), s(n), own2(n);
  double dof = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    const ReferenceScale& r = scales[static_cast<std::size_t>(i)];
    kc(i) = r.kc_V_per_dps;
    s(i) = r.u_shared_V_per_dps;
    own2(i) = r.u_own_V_per_dps * r.u_own_V_per_dps;
    dof = std::min(dof, r.dof);
  }
  out.covariance_V2_per_dps2.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const double m = std::min(s(i), s(j));
      out.covariance_V2_per_dps2(i, j) = m * m + (i == j ? own2(i) : 0.0);
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(out.covariance_V2_per_dps2);
  const Eigen::VectorXd w = llt.solve(Eigen::VectorXd::Ones(n));
  const double info = w.sum();
  const double mean = w.dot(kc) / info;
  out.weights.assign(w.data(), w.data() + n);
  for (double& x : out.weights) x /= info;
  out.kc_V_per_dps = t_estimate(mean, std::sqrt(1.0 / info), dof,
                                "generalized least squares over every reference's Kc with the "
                                "covariance of their shared and own uncertainty parts");
  const Eigen::VectorXd r = kc.array() - mean;
  out.chi_square = r.dot(llt.solve(r));
  out.chi_square_dof = static_cast<int>(n) - 1;
  out.p_value = 1.0 - chi_square_cdf(out.chi_square, out.chi_square_dof);
  for (std::size_t a = 0; a < scales.size(); ++a) {
    for (std::size_t b = a + 1; b < scales.size(); ++b) {
      out.agreement.push_back(agreement_of(scales[a], scales[b]));
      out.consistent = out.consistent && !out.agreement.back().disagree;
    }
  }
  return out;
}

}  // namespace gyrorig::calib
