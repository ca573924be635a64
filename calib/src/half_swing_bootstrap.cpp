#include "half_swing_bootstrap.hpp"

#include <algorithm>
#include <cmath>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/calib/stats.hpp"

namespace gyrorig::calib {

using Eigen::Index;
using Eigen::VectorXd;

std::vector<IntegratedSums> half_swing_prefix(const HalfSwings& h, Index k0, Index k1) {
  std::vector<IntegratedSums> prefix(static_cast<std::size_t>(k1 - k0 + 1));
  for (Index k = k0; k < k1; ++k) {
    prefix[static_cast<std::size_t>(k - k0 + 1)] = prefix[static_cast<std::size_t>(k - k0)];
    prefix[static_cast<std::size_t>(k - k0 + 1)] += integrated_sums(h, k, k + 1);
  }
  return prefix;
}

HalfSwingBlocks half_swing_blocks(const HalfSwingFit& h) {
  const Index k0 = h.begin, k1 = h.end;
  HalfSwingBlocks out;
  out.prefix = half_swing_prefix(h.half_swings, k0, k1);
  out.count = k1 - k0;
  VectorXd resid(out.count);
  for (Index k = 0; k < out.count; ++k) {
    resid(k) = h.half_swings.integral_Vs(k0 + k) -
               h.fit.kc_V_per_dps * h.half_swings.delta_theta_deg(k0 + k) -
               h.fit.zero_bias_offset_V * h.half_swings.duration_s(k0 + k);
  }
  out.block_length = block_length(out.count, integrated_autocorrelation_time(resid, out.count / 4));
  return out;
}

// The integrated Kc is row 1 of (A'A)^-1 A' applied to the half swings' integrals (A: their
// angle changes and durations), each integral dt times a trapezoid over its samples, so a
// volt added to sample i moves Kc by dt w_i q_k: the residual bootstrap can then draw the
// integrated form on the same residual as the cubic.
VectorXd integrated_influence(const BootstrapInput& in) {
  const Index n_sw = in.omega_swing.size();
  VectorXd h = VectorXd::Zero(n_sw);
  const HalfSwings& hs = in.half.half_swings;
  const IntegratedSums s = integrated_sums(hs, in.half.begin, in.half.end);
  const double det = s.dd * s.TT - s.dT * s.dT;
  if (!(std::abs(det) > 0.0)) return h;
  for (Index k = in.half.begin; k < in.half.end; ++k) {
    const Index a = in.half.ends[static_cast<std::size_t>(k)].index - in.swing.begin;
    const Index b = in.half.ends[static_cast<std::size_t>(k + 1)].index - in.swing.begin;
    if (b <= a) continue;
    const double q = (hs.delta_theta_deg(k) * s.TT - hs.duration_s(k) * s.dT) / det;
    const double dt = hs.duration_s(k) / static_cast<double>(b - a);
    for (Index i = std::max<Index>(a, 0); i <= std::min(b, n_sw - 1); ++i) {
      h(i) += (i == a || i == b ? 0.5 : 1.0) * dt * q;
    }
  }
  return h;
}

// The integrated form's own replicates (half-swing blocks) hold its variance best: they see
// the turning points' angle noise as the integrated form does, which the residual of the
// cubic sees only through the filtered rate. The cubic's replicates come from the residual,
// so the two are drawn apart; what ties them is carried by regressing c_u's residual draws
// on the integrated form's own residual draws (gamma), and letting each half-swing replicate
// move c_u by gamma times its own deviation, plus the part of c_u the integrated form does
// not explain. With the swing's noise alone the interval, added in quadrature, was 0.80 of
// the spread over seeds; drawn on the residual alone, 0.83. A block of large early half
// swings also bends its replicate more than one of small late ones: that is the resampling,
// not the noise, and each replicate's own beta of the cubes takes it out. Left in, the
// interval against an exact reference was 5.7 times the error (mean NEES 0.031 over 20 seeds
// of the paper's rig; 0.38 without it).
void integrated_with_bend(const ZeroRateBend* bend, double kc_int, IntegratedDraws& r) {
  const std::size_t B = r.kc.size();
  if (!bend || B < 2) {
    for (std::size_t b = 0; b < B; ++b) r.kc[b] *= r.pot[b];
    return;
  }
  double mk = 0.0, mc = 0.0;
  for (std::size_t b = 0; b < B; ++b) mk += r.residual[b], mc += r.cubic[b];
  mk /= static_cast<double>(B);
  mc /= static_cast<double>(B);
  double skk = 0.0, skc = 0.0;
  for (std::size_t b = 0; b < B; ++b) {
    skk += (r.residual[b] - mk) * (r.residual[b] - mk);
    skc += (r.residual[b] - mk) * (r.cubic[b] - mc);
  }
  const double gamma = skk > 0.0 ? skc / skk : 0.0;
  const double peak3 = std::pow(bend->peak_dps, 3);
  for (std::size_t b = 0; b < B; ++b) {
    // What the replicate's half swings bend it by beyond the whole swing's, with the cubic
    // this swing shows (ZeroRateBend::cubes): not noise, so not in its deviation.
    const double resampled_bend =
        r.beta_dps2.empty() ? 0.0 : bend->c_u_V * (r.beta_dps2[b] / peak3 - bend->g_integrated);
    const double own = r.kc[b] - resampled_bend - kc_int;
    const double c = bend->c_u_V + gamma * own + (r.cubic[b] - gamma * r.residual[b]);
    r.kc[b] = (kc_int + own - bend->g_integrated * c) * r.pot[b];
  }
}

}  // namespace gyrorig::calib
