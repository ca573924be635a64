#include "calibration_bootstrap.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "gyrorig/calib/bootstrap.hpp"
#include "gyrorig/calib/stats.hpp"
#include "half_swing_bootstrap.hpp"
#include "normal_equations.hpp"

namespace gyrorig::calib {

using Eigen::Index;
using Eigen::VectorXd;

namespace {

// Pointwise Kc at the samples of the swing it uses, in swing order, and its ZB sensitivity
// 1 / omega there. A replicate's block [st, st + L) of swing samples is the run of used
// samples [first[st], first[st + L]): a replicate recounts only what it uses, and its values
// are computed for every used sample in one pass the compiler vectorises (the same arithmetic
// per sample as a loop over the blocks, so the same intervals to the bit).
struct SwingPointwise {
  std::vector<Index> first;  // n_sw + 1: how many used samples precede swing sample i
  VectorXd kc, inv_w;        // at the used samples
};

SwingPointwise swing_pointwise(const BootstrapInput& in) {
  const Index n_sw = in.omega_swing.size();
  const PointwiseScale& pw = in.paper.pointwise;
  const auto n_used = static_cast<Index>(pw.index.size());
  SwingPointwise p;
  p.first.assign(static_cast<std::size_t>(n_sw + 1), 0);
  p.kc = pw.kc_V_per_dps;
  p.inv_w.resize(n_used);
  for (Index j = 0; j < n_used; ++j) {
    const Index i = pw.index[static_cast<std::size_t>(j)] - in.swing.begin;
    p.inv_w(j) = 1.0 / in.omega_swing(i);
    ++p.first[static_cast<std::size_t>(i + 1)];
  }
  for (std::size_t i = 1; i < p.first.size(); ++i) p.first[i] += p.first[i - 1];
  return p;
}

// For the histogram, the pot's error enters sample by sample: a coefficient error dc makes
// the local slope, and so Kc(t), wrong by the factor 1 + dp'(theta) / p'(theta), which
// differs along the swing for a curved fit. Each replicate draws dc ~ N(0, C) (C the static
// fit's covariance) and rescales every Kc(t); a single effective slope would miss how the
// mode samples that error.
struct PotErrorBasis {
  bool per_sample = false;
  Index m = 0;                  // coefficients
  Eigen::MatrixXd slope_basis;  // used samples x m: d(ratio)/dc_k (column 0 unused)
  Eigen::MatrixXd cov_root;     // cov_root * cov_root' = C
};

PotErrorBasis pot_error_basis(const BootstrapInput& in) {
  const PotFit& pot = in.pot;
  PotErrorBasis e;
  e.m = pot.coefficients.size();
  e.per_sample = pot.from_table && pot.coefficient_covariance.rows() == e.m && e.m > 1;
  if (!e.per_sample) return e;
  const Index m_c = e.m;
  const std::vector<Index>& used = in.paper.pointwise.index;
  e.slope_basis = Eigen::MatrixXd::Zero(static_cast<Index>(used.size()), m_c);
  for (std::size_t j = 0; j < used.size(); ++j) {
    const double th = in.angle_deg(used[j]);
    double dp = 0.0, p = 1.0;
    for (Index k = 1; k < m_c; ++k, p *= th) dp += static_cast<double>(k) * pot.coefficients(k) * p;
    p = 1.0;
    for (Index k = 1; k < m_c; ++k, p *= th) {
      e.slope_basis(static_cast<Index>(j), k) = static_cast<double>(k) * p / dp;
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(pot.coefficient_covariance);
  e.cov_root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  return e;
}

// The least-squares and Deming replicates resample the swing in runs of whole half swings,
// cut where the gyro crosses zero (the reference rate is zero there). The reference rate's
// noise is the derivative of the pot's: over a contiguous stretch its sum against omega
// telescopes (by parts, sum omega_i delta_i = -sum omega'_i eta_i + omega eta at the ends, eta
// the filtered angle noise), but a block cut where omega is not zero keeps its end terms, and
// a replicate's blocks, drawn apart, no longer cancel them: cutting anywhere, blocks of 2 taps
// made Deming's standard error 1.27 times the spread of Kc over seeds with a noisy pot.
struct SwingUnits {
  std::vector<Index> cuts;  // swing samples: 0, the half swings' ends inside, n_sw
  Index per_block = 1;      // half swings a block: about the block length, an even number
  Index count() const { return static_cast<Index>(cuts.size()) - 1; }
};

SwingUnits swing_units(const BootstrapInput& in) {
  const Index n_sw = in.omega_swing.size();
  SwingUnits u;
  u.cuts.push_back(0);
  for (const TurningPoint& e : in.half.ends) {
    const Index c = e.index - in.swing.begin;
    if (c > u.cuts.back() && c < n_sw) u.cuts.push_back(c);
  }
  u.cuts.push_back(n_sw);
  const double per_block =
      static_cast<double>(in.lines.block_length * u.count()) / static_cast<double>(n_sw);
  // An even number of half swings: a run is then whole periods, over which omega sums to
  // about nothing, so the level a residual run carries from where it was drawn (the gyro's
  // slow wander) moves a replicate's slope as little as the wander moves the swing's own.
  // Over an odd number the run's omega sums to a half swing's, and levels drawn apart
  // scattered the replicates by the wander's whole range over the swing.
  const Index whole = std::max<Index>(1, std::lround(per_block));
  u.per_block = std::min<Index>(whole + whole % 2, u.count());
  return u;
}

// Least squares resamples the residual of V = a + b omega + c omega^3 over the swing, not the
// (omega, V) pairs: the line's slope is a fixed function of this swing's rates, and with a
// bent gyro a run of large early half swings draws a steeper line than a run of small late
// ones, so resampled pairs scatter by the bend (four times the spread over seeds against an
// exact reference; docs/calibrate.md, "Uncertainty budget"). A replicate's slope is the
// line's plus sum w_i r*_i / S_ww, w = omega - mean: the omitted cubic is in the fitted part,
// which every replicate shares. The residual runs are laid over the swing's own runs of whole
// half swings, where omega crosses zero, so the reference noise's sum against w still
// telescopes whatever run the residual is taken from.
struct LineResiduals {
  VectorXd w, r;
  VectorXd h_c;    // c_u's influence: row 3 of (X'X)^-1 X', so c_u's error is sum h_c,i r_i
  VectorXd h_int;  // the integrated Kc's, through each half swing's trapezoid (with a bend)
  double s_ww = 0.0;
};

LineResiduals line_residuals(const BootstrapInput& in) {
  const Index n = in.omega_swing.size();
  LineResiduals out;
  out.w = (in.omega_swing.array() - in.omega_swing.mean()).matrix();
  out.s_ww = out.w.squaredNorm();
  const double peak = in.omega_swing.cwiseAbs().maxCoeff();
  Eigen::MatrixXd X(n, 3);
  X.col(0).setOnes();
  X.col(1) = in.omega_swing / (peak > 0.0 ? peak : 1.0);
  X.col(2) = X.col(1).array().cube().matrix();
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(gram(X));
  const Eigen::Vector3d b = ldlt.solve(cross(X, in.lines.V));
  out.r = in.lines.V - X * b;
  out.h_c = X * ldlt.solve(Eigen::Vector3d::UnitZ());
  return out;
}

struct ReplicateSetup {
  SwingPointwise pointwise;
  HalfSwingBlocks half;
  PotErrorBasis pot;
  SwingUnits units;
  LineResiduals residuals;
  bool bend = false;  // the residual also draws the cubic and the integrated form
  // With a bend: prefix sums of (omega, omega^3) over the swing and the slope of the one on
  // the other over all of it, deg^2/s^2, for Deming's replicates.
  std::vector<LineSums> cubic_pairs;
  double cubic_beta_dps2 = 0.0;
};

struct ResidualSums {
  double w = 0.0, c = 0.0, integ = 0.0;
};

// sum w_i r*_i (and, with a bend, h_c and h_int against r*) over the swing's runs of
// units.per_block half swings, each run's residual taken from a start drawn uniformly over
// the swing.
ResidualSums resampled_residual_sums(const ReplicateSetup& su, Rng& rng) {
  const SwingUnits& u = su.units;
  const LineResiduals& lr = su.residuals;
  const auto n = static_cast<Index>(lr.r.size());
  ResidualSums sum;
  for (Index k = 0; k < u.count(); k += u.per_block) {
    const Index a = u.cuts[static_cast<std::size_t>(k)];
    const Index b = u.cuts[static_cast<std::size_t>(std::min(k + u.per_block, u.count()))];
    const Index len = b - a;
    const auto s = static_cast<Index>(rng.below(static_cast<std::uint64_t>(n - len + 1)));
    sum.w += lr.w.segment(a, len).dot(lr.r.segment(s, len));
    if (su.bend) {
      sum.c += lr.h_c.segment(a, len).dot(lr.r.segment(s, len));
      sum.integ += lr.h_int.segment(a, len).dot(lr.r.segment(s, len));
    }
  }
  return sum;
}

struct Replicates {
  std::vector<double> mode, ls, tls;
  std::vector<double> ls_bend;  // g_line c_u* of least squares' replicates, with a bend
  IntegratedDraws integ;
};

// What a replicate's recount reuses: each used sample's position in bins and its bin, the
// samples outside the histogram in one extra bin that is then dropped (so the count itself
// has no branch), and four copies of the counts with that bin.
struct RecountScratch {
  VectorXd pos;
  std::vector<std::int32_t> bin;
  std::vector<long> counts;
  std::vector<Index> sorted_starts;
  std::vector<std::pair<Index, Index>> runs;
};

// The used samples the replicate's blocks cover, as disjoint runs [begin, end) in order: blocks
// drawn with replacement cover about 1 - 1/e of the swing, and only those samples need their
// position in bins, which each sample computes alone, so the counts are what they were.
void covered_runs(const std::vector<Index>& starts, Index L, const std::vector<Index>& first,
                  RecountScratch& scratch) {
  scratch.sorted_starts.assign(starts.begin(), starts.end());
  std::sort(scratch.sorted_starts.begin(), scratch.sorted_starts.end());
  scratch.runs.clear();
  for (Index st : scratch.sorted_starts) {
    const Index a = first[static_cast<std::size_t>(st)];
    const Index b = first[static_cast<std::size_t>(st + L)];
    if (a == b) continue;
    if (!scratch.runs.empty() && a <= scratch.runs.back().second) {
      scratch.runs.back().second = std::max(scratch.runs.back().second, b);
    } else {
      scratch.runs.emplace_back(a, b);
    }
  }
}

// Recounts hb with the replicate's blocks of pointwise Kc, shifted by the ZB error dzb and
// rescaled by the pot coefficient error dc; returns the replicate's mode.
double replicate_mode(Histogram& hb, const ReplicateSetup& su, const VectorXd& dc, double dzb,
                      const std::vector<Index>& starts, Index L, RecountScratch& scratch) {
  const double lo = hb.edges(0), inv_bw = 1.0 / hb.bin_width;
  const auto bins = static_cast<std::int32_t>(hb.counts.size());
  const auto top = static_cast<double>(bins);
  const SwingPointwise& pw = su.pointwise;
  const Index n_used = pw.kc.size();
  scratch.pos.resize(n_used);
  scratch.bin.resize(static_cast<std::size_t>(n_used));
  double* pos = scratch.pos.data();
  std::int32_t* bin = scratch.bin.data();
  const double *kc = pw.kc.data(), *inv_w = pw.inv_w.data();
  covered_runs(starts, L, pw.first, scratch);
  for (const auto& [run_begin, run_end] : scratch.runs) {
    if (su.pot.per_sample) {
      // The ratio 1 + sum_k basis_k dc_k, summed in k's order as for one sample alone
      // (per_sample has m > 1, so there is a k = 1), a chunk of samples at a time so that its
      // passes over k stay in the cache.
      constexpr Index kChunk = 512;
      for (Index c0 = run_begin; c0 < run_end; c0 += kChunk) {
        const Index c1 = std::min(run_end, c0 + kChunk);
        const double* basis1 = su.pot.slope_basis.col(1).data();
        const double d1 = dc(1);
        for (Index c = c0; c < c1; ++c) pos[c] = 1.0 + basis1[c] * d1;
        for (Index k = 2; k < su.pot.m; ++k) {
          const double* basis = su.pot.slope_basis.col(k).data();
          const double d = dc(k);
          for (Index c = c0; c < c1; ++c) pos[c] += basis[c] * d;
        }
        for (Index c = c0; c < c1; ++c) {
          pos[c] = ((kc[c] - dzb * inv_w[c]) * pos[c] - lo) * inv_bw;
        }
      }
    } else {
      for (Index c = run_begin; c < run_end; ++c) pos[c] = ((kc[c] - dzb * inv_w[c]) - lo) * inv_bw;
    }
    // Half-open bins; NaN fails both tests and lands outside too.
    for (Index c = run_begin; c < run_end; ++c) {
      bin[c] = pos[c] >= 0.0 && pos[c] < top ? static_cast<std::int32_t>(pos[c]) : bins;
    }
  }
  // Neighbouring samples mostly share a bin, and one array of counts would make each increment
  // wait for the one before it (a store and a load of one address): four copies, taken in
  // turn, then summed (integers: the same histogram).
  const auto stride = static_cast<std::size_t>(bins) + 1;
  scratch.counts.assign(4 * stride, 0L);
  long *c0 = scratch.counts.data(), *c1 = c0 + stride, *c2 = c1 + stride, *c3 = c2 + stride;
  for (Index st : starts) {
    Index c = pw.first[static_cast<std::size_t>(st)];
    const Index end = pw.first[static_cast<std::size_t>(st + L)];
    for (; c + 4 <= end; c += 4) {
      ++c0[bin[c]];
      ++c1[bin[c + 1]];
      ++c2[bin[c + 2]];
      ++c3[bin[c + 3]];
    }
    for (; c < end; ++c) ++c0[bin[c]];
  }
  for (std::int32_t j = 0; j < bins; ++j) hb.counts[j] = c0[j] + c1[j] + c2[j] + c3[j];
  hb.modal_bin = std::max_element(hb.counts.begin(), hb.counts.end()) - hb.counts.begin();
  return histogram_mode(hb);
}

// The draws keep one order per replicate (slope, coefficients, ZB, swing blocks, half-swing
// blocks): the intervals are reproducible only as long as that order is. The lines' runs of
// half swings come from their own stream, line_rng, so the other methods' replicates stay
// what they were before the lines had blocks of their own.
Replicates draw_replicates(const BootstrapInput& in, const ReplicateSetup& su, Rng& rng,
                           Rng& line_rng, Rng& residual_rng, int B) {
  const Index n_sw = in.omega_swing.size(), L = in.lines.block_length;
  const Index m_hs = su.half.count, L_hs = su.half.block_length;
  Replicates r;
  r.mode.reserve(B);
  r.ls.reserve(B);
  r.tls.reserve(B);
  r.integ.kc.reserve(B);
  VectorXd dc = VectorXd::Zero(su.pot.m), zc(su.pot.m);
  std::vector<Index> starts, line_starts, hs_starts;
  const SwingUnits& units = su.units;
  Histogram hb = in.paper.histogram;
  const ZeroRateBend* bend = in.bend;
  RecountScratch scratch;
  for (int b = 0; b < B; ++b) {
    const double z = rng.normal();
    const double f_pw = su.pot.per_sample ? 1.0 : 1.0 + in.pot_slope.pointwise * z;
    if (su.pot.per_sample) {
      for (Index k = 0; k < su.pot.m; ++k) zc(k) = rng.normal();
      dc = su.pot.cov_root * zc;
    }
    const double f_sw = 1.0 + in.pot_slope.swing * z;
    const double f_hs = 1.0 + in.pot_slope.half_swings * z;
    const double dzb = in.zero_bias_std_V * rng.normal();
    draw_block_starts(rng, n_sw, L, starts);
    r.mode.push_back(replicate_mode(hb, su, dc, dzb, starts, L, scratch) * f_pw);
    draw_block_starts(line_rng, units.count(), units.per_block, line_starts);
    LineSums s;
    for (Index st : line_starts) {
      s += in.lines.prefix[static_cast<std::size_t>(units.cuts[st + units.per_block])] -
           in.lines.prefix[static_cast<std::size_t>(units.cuts[st])];
    }
    const ResidualSums rs = resampled_residual_sums(su, residual_rng);
    const double c_star = bend ? bend->c_u_V + rs.c : 0.0;
    const double ls_bend = bend ? bend->g_line * c_star : 0.0;
    r.ls.push_back((in.lines.least_squares.slope + rs.w / su.residuals.s_ww - ls_bend) * f_sw);
    if (bend) r.ls_bend.push_back(ls_bend * f_sw);
    // Resampled pairs scatter by the bend too (a run of large half swings draws a steeper
    // line): each replicate's own slope of omega^3 on omega, beyond the swing's, times the
    // cubic this swing shows, is taken out. Left in, Deming's interval was 4 times its spread
    // over seeds against an exact reference (mean NEES 0.063 over 20 seeds; 0.49 without).
    double resampled_bend = 0.0;
    if (bend && !su.cubic_pairs.empty()) {
      LineSums sc;
      for (Index st : line_starts) {
        sc += su.cubic_pairs[static_cast<std::size_t>(units.cuts[st + units.per_block])] -
              su.cubic_pairs[static_cast<std::size_t>(units.cuts[st])];
      }
      resampled_bend = bend->c_u_V / std::pow(bend->peak_dps, 3) *
                       (ols_line(sc, in.lines.x0).slope - su.cubic_beta_dps2);
    }
    const double tls_bend = bend ? bend->g_line * c_star : 0.0;
    r.tls.push_back((deming_line(s, in.lines.deming_lambda, in.lines.x0, in.lines.y0).slope -
                     resampled_bend - tls_bend) *
                    f_sw);
    draw_block_starts(rng, m_hs, L_hs, hs_starts);
    IntegratedSums is, ic;
    for (Index st : hs_starts) {
      is += su.half.prefix[static_cast<std::size_t>(st + L_hs)] -
            su.half.prefix[static_cast<std::size_t>(st)];
      if (!su.half.cubic_prefix.empty()) {
        ic += su.half.cubic_prefix[static_cast<std::size_t>(st + L_hs)] -
              su.half.cubic_prefix[static_cast<std::size_t>(st)];
      }
    }
    r.integ.kc.push_back(solve_integrated(is).kc_V_per_dps);
    if (!su.half.cubic_prefix.empty())
      r.integ.beta_dps2.push_back(solve_integrated(ic).kc_V_per_dps);
    r.integ.pot.push_back(f_hs);
    if (bend) {
      r.integ.residual.push_back(rs.integ);
      r.integ.cubic.push_back(rs.c);
    }
  }
  return r;
}

}  // namespace

BootstrapScales bootstrap_scales(const BootstrapInput& in, std::uint64_t seed, int B) {
  // The stream follows the channel's name, not its place in the list, so a channel's
  // intervals do not depend on which others are calibrated with it.
  const std::uint64_t channel_seed = derive_seed(seed, core::fnv1a64(in.channel));
  Rng rng(channel_seed), line_rng(derive_seed(channel_seed, core::fnv1a64("line blocks")));
  Rng residual_rng(derive_seed(channel_seed, core::fnv1a64("line residual blocks")));
  ReplicateSetup su{swing_pointwise(in),
                    half_swing_blocks(in.half),
                    pot_error_basis(in),
                    swing_units(in),
                    line_residuals(in),
                    false,
                    {},
                    0.0};
  if (in.bend) {
    su.bend = true;
    su.residuals.h_int = integrated_influence(in);
    if (in.bend->cubes) {
      su.half.cubic_prefix = half_swing_prefix(*in.bend->cubes, in.half.begin, in.half.end);
    }
    const VectorXd omega3 = in.omega_swing.array().cube().matrix();
    su.cubic_pairs = line_prefix_sums(in.omega_swing, omega3, in.lines.x0, 0.0);
    su.cubic_beta_dps2 = ols_line(su.cubic_pairs.back(), in.lines.x0).slope;
  }
  Replicates r = draw_replicates(in, su, rng, line_rng, residual_rng, B);
  integrated_with_bend(in.bend, in.half.fit.kc_V_per_dps, r.integ);
  // Degrees of freedom of a bootstrap variance: about one per independent block.
  const std::string how = "moving-block bootstrap";
  const Index n_sw = in.omega_swing.size();
  const auto dof_sw = static_cast<double>(std::max<Index>(1, n_sw / in.lines.block_length - 1));
  const auto dof_lines =
      static_cast<double>(std::max<Index>(1, su.units.count() / su.units.per_block - 1));
  const auto dof_hs =
      static_cast<double>(std::max<Index>(1, su.half.count / su.half.block_length - 1));
  // The replicates are of the corrected Kc0 = K - g c_u; the value stays K, so the standard
  // error is Kc0's divided by the factor Kc0 / K the correction applies.
  const auto scale = [&](ScaleMethod m, double value, const std::vector<double>& reps, double dof,
                         double g) {
    const double corrected = in.bend ? value - g * in.bend->c_u_V : value;
    const double factor = value != 0.0 && corrected != 0.0 ? std::abs(corrected / value) : 1.0;
    return scale_estimate(
        m, t_estimate(value, summarize_replicates(reps).std_error / factor, dof,
                      in.bend ? how + " of the scale at zero rate (the cubic refitted on each "
                                      "replicate's samples)"
                              : how));
  };
  const double g_line = in.bend ? in.bend->g_line : 0.0;
  const double g_int = in.bend ? in.bend->g_integrated : 0.0;
  BootstrapScales out;
  out.histogram_mode =
      scale(ScaleMethod::histogram_mode, in.paper.kc_V_per_dps, r.mode, dof_sw, 0.0);
  out.least_squares =
      scale(ScaleMethod::least_squares, in.lines.least_squares.slope, r.ls, dof_lines, g_line);
  out.total_least_squares =
      scale(ScaleMethod::total_least_squares, in.lines.deming.slope, r.tls, dof_lines, g_line);
  out.integrated =
      scale(ScaleMethod::integrated, in.half.fit.kc_V_per_dps, r.integ.kc, dof_hs, g_int);
  out.integrated_block_length = su.half.block_length;
  if (in.bend) {
    const double kc0 = in.lines.least_squares.slope - g_line * in.bend->c_u_V;
    out.bend_line_rel_std =
        kc0 != 0.0 ? summarize_replicates(r.ls_bend).std_error / std::abs(kc0) : 0.0;
  }
  return out;
}

}  // namespace gyrorig::calib
