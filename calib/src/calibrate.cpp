#include "gyrorig/calib/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "calibration_bootstrap.hpp"
#include "gyro_alignment.hpp"
#include "gyro_zero_bias.hpp"
#include "gyrorig/calib/zero_rate_scale.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"
#include "input_checks.hpp"
#include "measurement_noise.hpp"
#include "pot_slope_uncertainty.hpp"
#include "reference_signals.hpp"
#include "rest_periods.hpp"
#include "rounded_noise.hpp"
#include "scale_methods.hpp"
#include "swing_detection.hpp"

namespace gyrorig::calib {
namespace {

using Eigen::Index;
using Eigen::VectorXd;

// What every gyro channel is calibrated against: computed once per recording.
struct Reference {
  const CalibrationInput& input;
  const CalibrationOptions& options;
  double fs_Hz;
  const ReferenceSignals& signals;
  const RestSamples& rest;
  const Swing& swing;
  const PendulumFit& pendulum;
  double noise_variance;  // of the filtered rate, for the errors-in-variables fit
  const VectorXd& omega_swing;
  double angle_lsb_deg;  // the reference angle's step
};

// About the chip's own axis: the value and its interval mirrored for a reversed mounting.
ScaleEstimate signed_by(ScaleEstimate e, int sign) {
  if (sign >= 0) return e;
  e.value = -e.value;
  const double lo = -e.ci95_hi;
  e.ci95_hi = -e.ci95_lo;
  e.ci95_lo = lo;
  return e;
}

// Each method's correction to the slope at zero rate (zero_rate_scale.hpp): least squares and
// Deming by the line's beta, the integrated form by its half swings' own beta. The histogram's
// Kc(t) already had c omega^2 taken off (without_bend), so only c's uncertainty is left: the
// mode moves with c by the mean omega^2 of the samples in its bin.
struct BendCorrections {
  ScaleCorrection line, integrated, histogram_mode;
  ZeroRateWeights weights;  // the betas above, for the pot's share (pot_slope_uncertainty.hpp)
  HalfSwings cubes;         // the half swings' beta is fitted to, for the bootstrap's blocks
};

BendCorrections bend_corrections(const ZeroRateScale& z, const PaperScale& paper,
                                 const HalfSwingFit& half, const Reference& ref) {
  BendCorrections b;
  b.line = z.correction;
  const ReferenceSignals& sig = ref.signals;
  b.cubes = half_swing_cubes(half, sig.omega_dps, sig.angle_deg, ref.fs_Hz);
  b.weights.beta_integrated_dps2 = fit_integrated(b.cubes, half.begin, half.end).kc_V_per_dps;
  b.integrated = bend_correction(z, b.weights.beta_integrated_dps2, half.fit.kc_V_per_dps);
  const Histogram& h = paper.histogram;
  const double lo = h.edges(h.modal_bin), hi = h.edges(h.modal_bin + 1);
  double sum_w2 = 0.0;
  long n = 0;
  for (std::size_t k = 0; k < paper.pointwise.index.size(); ++k) {
    const double kc = paper.pointwise.kc_V_per_dps(static_cast<Index>(k));
    if (kc < lo || kc >= hi) continue;
    sum_w2 += std::pow(sig.omega_dps(paper.pointwise.index[k]), 2);
    ++n;
  }
  b.histogram_mode = bend_correction(z, 0.0, paper.kc_V_per_dps);
  if (n > 0) b.weights.histogram_mean_w2_dps2 = sum_w2 / static_cast<double>(n);
  if (n > 0 && paper.kc_V_per_dps != 0.0) {
    b.histogram_mode.rel_std = z.cubic_std_error_V_per_dps3 * b.weights.histogram_mean_w2_dps2 /
                               std::abs(paper.kc_V_per_dps);
  }
  return b;
}

// The fits' by-products the calibration file and the figures report.
void record_fits(const PaperScale& paper, const SwingLineFits& lines, const HalfSwingFit& half,
                 const PotSlopeUncertainty& pot, GyroCalibration& out) {
  out.pointwise = paper.pointwise;
  out.histogram = paper.histogram;
  out.least_squares_zero_bias_V = lines.least_squares.intercept;
  out.least_squares_naive_std_error = lines.naive_std_error;
  out.block_length = lines.block_length;
  out.deming_lambda = lines.deming_lambda;
  out.n_half_swings = half.end - half.begin;
  out.integrated_zero_bias_offset_V = half.fit.zero_bias_offset_V;
  out.pot_slope_rel_std_pointwise = pot.pointwise;
  out.pot_slope_rel_std_swing = pot.swing;
  out.pot_slope_rel_std_half_swings = pot.half_swings;
}

// The least-squares Kc's budget from the recording's rest scatter, the swing and the fits.
UncertaintyBudget budget_of(const GyroSignal& g, const Reference& ref, const BootstrapScales& boot,
                            const PotSlopeUncertainty& pot, const BendCorrections& bend,
                            const GyroCalibration& out) {
  const CalibrationInput& in = ref.input;
  BudgetInput b;
  b.kc_V_per_dps = out.least_squares.value;
  const SwingMoments m = swing_moments(ref.omega_swing, ref.fs_Hz);
  b.s_omega_dps2 = m.s_omega_dps2;
  b.s_alpha_dps2_per_s2 = m.s_alpha_dps2_per_s2;
  b.beta_dps2 = m.beta_dps2;
  b.s_cubic_resid_dps6 = m.s_cubic_resid_dps6;
  b.s_cubic_rate_dps6_per_s2 = m.s_cubic_rate_dps6_per_s2;
  b.s_alpha_cubic_rate_dps4_per_s2 = m.s_alpha_cubic_rate_dps4_per_s2;
  b.swing_frequency_Hz = out.output_filter.swing_frequency_Hz;
  b.sample_rate_Hz = ref.fs_Hz;
  b.gyro_rest_variance_V2 = pooled_variance(g.V, ref.rest.windows);
  b.gyro_lsb_V = in.gyro_lsb_V;
  b.gyro_rest_dof = std::max(
      1.0, static_cast<double>(out.zero_bias.n_samples) / std::max(1.0, out.zero_bias.tau_samples) -
               1.0);
  b.angle_rest_variance_deg2 = pooled_variance(ref.signals.angle_deg, ref.rest.windows);
  b.angle_lsb_deg = ref.angle_lsb_deg;
  b.angle_rest_dof = b.gyro_rest_dof;
  const ScaleEstimate& ls = boot.least_squares;
  b.swing_bootstrap_rel_variance =
      std::max(0.0, std::pow(ls.std_error / ls.value, 2) - std::pow(pot.swing, 2) -
                        std::pow(boot.bend_line_rel_std, 2));
  b.swing_bootstrap_dof = ls.dof;
  const PotFit& p = ref.signals.pot;
  b.reference_scale_rel_std = pot.swing;
  b.reference_scale_dof =
      p.from_table ? static_cast<double>(p.n_points - p.coefficients.size()) : 0.0;
  b.reference_scale_note = p.from_table ? "the static pot table's fit (its coefficient covariance)"
                                        : "the pot slope given, with its stated uncertainty";
  b.reference_is_encoder = in.reference_is_encoder;
  b.eccentricity_arcsec = in.reference_eccentricity_arcsec;
  b.output_filter = dc_correction(out.output_filter);
  b.bend = bend.line;
  b.bend.rel_std = boot.bend_line_rel_std;
  b.bend_applied = ref.options.zero_rate_scale;
  b.bend_shift_pct = out.nonlinearity.slope_shift_pct;
  b.clock_tolerance_ppm = ref.options.clock_tolerance_ppm;
  b.clock_fit_rel_std = in.clock_fit_rel_std;
  b.clock_fit_dof = in.clock_fit_dof;
  return uncertainty_budget(b);
}

// The anharmonic self-calibration (anharmonic.hpp): from the gyro alone, its crossings on the
// ZPLP's output (zero phase: the half periods are the gyro's own) past a hysteresis of five
// filtered noise sds and an ADC step, over the swing's samples.
AnharmonicFit anharmonic_fit(const VectorXd& V, const AlignedGyro& gyro, double zb,
                             double hysteresis_V, const Reference& ref,
                             bool correct_losses = true) {
  GyroHalfSwings h = gyro_half_swings(V, gyro.filtered, zb, hysteresis_V, ref.input.t_s(0),
                                      ref.fs_Hz, ref.swing.begin, ref.swing.end);
  const VectorXd k = zero_phase_kernel(ref.signals.zplp);
  const Eigen::Index c = k.size() / 2;
  for (Eigen::Index j = 0; j < k.size(); ++j) {
    h.kink_lag_s += k(j) * static_cast<double>(std::abs(j - c)) / ref.fs_Hz;
  }
  AnharmonicOptions options;
  options.correct_losses = correct_losses;
  return fit_anharmonic(h, options);
}

// At zero rate the cubic's bend comes off the output first (anharmonic.hpp's
// without_output_bend: the shape k3 / k1^3 holds nothing of the pot's slope), and the fit with
// the bend on measures the shift, whose share of c's uncertainty joins the fit's own.
AnharmonicFit bend_corrected_fit(const GyroSignal& g, const AlignedGyro& gyro, double zb,
                                 double hysteresis_V, const Reference& ref, double line_slope,
                                 const ZeroRateScale& z) {
  const double k1 = line_slope * z.correction.factor;
  const double beta = z.cubic_V_per_dps3 / (k1 * k1 * k1);
  // No cubic to take off (none fitted, or a channel the swing does not turn): the plain fit.
  if (!std::isfinite(beta) || beta == 0.0) return anharmonic_fit(g.V, gyro, zb, hysteresis_V, ref);
  AnharmonicFit f = anharmonic_fit(without_output_bend(g.V, zb, beta), gyro, zb, hysteresis_V, ref);
  if (!f.estimated) return f;
  // The shift is linear in beta to this order; when the bent fit fails, twice beta gives it.
  AnharmonicFit other = anharmonic_fit(g.V, gyro, zb, hysteresis_V, ref);
  double sign = 1.0;
  if (!other.estimated) {
    other = anharmonic_fit(without_output_bend(g.V, zb, 2.0 * beta), gyro, zb, hysteresis_V, ref);
    sign = -1.0;
  }
  if (!other.estimated) {
    f.estimated = false;
    f.absent_reason = "the bend's share could not be measured: " + other.absent_reason;
    return f;
  }
  // The shift is the bend's only when both fits model the losses alike (they see nearly the
  // same spans, so this is rare); otherwise both go again without them.
  if (f.losses_corrected != other.losses_corrected) {
    const std::string why =
        f.losses_corrected ? other.losses_absent_reason : f.losses_absent_reason;
    f = anharmonic_fit(without_output_bend(g.V, zb, beta), gyro, zb, hysteresis_V, ref, false);
    other = anharmonic_fit(sign > 0.0 ? g.V : without_output_bend(g.V, zb, 2.0 * beta), gyro, zb,
                           hysteresis_V, ref, false);
    if (!f.estimated || !other.estimated) {
      f.estimated = false;
      f.absent_reason = "the bend's share could not be measured without the losses";
      return f;
    }
    f.losses_absent_reason = "one of the two bend fits had no losses (" + why + ")";
  }
  f.bend_corrected = true;
  f.bend_beta_per_V2 = beta;
  f.bend_shift_rel = sign * (f.kc_V_per_dps / other.kc_V_per_dps - 1.0);
  // beta's two shares: the swing's noise (c's Newey-West error) and the pot's shape.
  const double pot_rel =
      pot_bend_shape_rel_std(ref.signals.pot, ref.signals.angle_deg, ref.signals.omega_dps,
                             ref.swing, z.cubic_V_per_dps3 / k1);
  f.bend_rel_std = std::abs(f.bend_shift_rel) *
                   std::hypot(z.cubic_std_error_V_per_dps3 / z.cubic_V_per_dps3, pot_rel);
  return f;
}

void anharmonic_scale(const GyroSignal& g, const AlignedGyro& gyro, double zb, double var_gyro,
                      const Reference& ref, double line_slope, GyroCalibration& out) {
  const double hysteresis_V = 5.0 * std::sqrt(var_gyro) + ref.input.gyro_lsb_V;
  out.anharmonic_fit =
      ref.options.zero_rate_scale
          ? bend_corrected_fit(g, gyro, zb, hysteresis_V, ref, line_slope, out.nonlinearity)
          : anharmonic_fit(g.V, gyro, zb, hysteresis_V, ref);
  out.anharmonic = scale_estimate(ScaleMethod::anharmonic, Estimate{});
  const AnharmonicFit& f = out.anharmonic_fit;
  if (!f.estimated) return;
  // The bend's share is c's (Newey-West, dof taken as unbounded): Welch-Satterthwaite keeps
  // the fit's dof scaled by (u / u_fit)^4.
  const double u_fit = f.kc_std_error_V_per_dps;
  const double u = std::hypot(u_fit, f.bend_rel_std * f.kc_V_per_dps);
  std::string how = "Gauss-Newton covariance of the crossing times x their autocorrelation time";
  if (f.losses_corrected) how += ", with the losses' share";
  if (f.bend_corrected) how += f.losses_corrected ? " and the bend's" : ", with the bend's share";
  const ScaleEstimate kc = scale_estimate(
      ScaleMethod::anharmonic,
      t_estimate(f.kc_V_per_dps, u, u_fit > 0.0 ? f.dof * std::pow(u / u_fit, 4) : f.dof, how));
  // The direction is the only thing taken from the reference: least squares' sign, which
  // already carries the mounting's.
  out.anharmonic = signed_by(apply_correction(kc, dc_correction(out.output_filter)),
                             out.least_squares.value < 0.0 ? -1 : 1);
}

// Every Kc at DC, at zero rate when the bend is applied, about the chip's own axis. The
// bootstrap drew the cubic with least squares, Deming and the integrated form
// (calibration_bootstrap.hpp): their corrections move the value and add no uncertainty; the
// histogram's adds c's standard error through its bin's mean omega^2.
void report_scales(const BootstrapScales& boot, const BendCorrections& bend, int axis_sign,
                   GyroCalibration& out) {
  const ScaleCorrection dc = dc_correction(out.output_filter);
  const auto to_dc_zero_rate = [&](const ScaleEstimate& e, const ScaleCorrection& zero_rate) {
    return signed_by(apply_correction(apply_correction(e, zero_rate), dc), axis_sign);
  };
  const auto drawn = [](ScaleCorrection c) {
    c.rel_std = 0.0;
    return c;
  };
  out.histogram_mode = to_dc_zero_rate(boot.histogram_mode, bend.histogram_mode);
  out.least_squares = to_dc_zero_rate(boot.least_squares, drawn(bend.line));
  out.total_least_squares = to_dc_zero_rate(boot.total_least_squares, drawn(bend.line));
  out.integrated = to_dc_zero_rate(boot.integrated, drawn(bend.integrated));
}

GyroCalibration calibrate_gyro_on(const GyroSignal& g, const Reference& ref, const Clipping& clip) {
  const ReferenceSignals& sig = ref.signals;
  const CalibrationOptions& opt = ref.options;
  GyroCalibration out;
  out.name = g.name;
  out.datasheet = g.datasheet;
  out.clipping = clip;
  check_gyro_varies(g);
  const ZeroBiasStep zb_step = zero_bias_at_rest(g.V, ref.rest, ref.input.gyro_lsb_V);
  out.zero_bias = zb_step.zero_bias;
  out.zero_bias_V = zb_step.zero_bias_V;
  const double zb = out.zero_bias.value_V;
  AlignedGyro gyro = align_gyro(g.V, sig.zplp, sig.omega_dps, ref.swing, opt);
  out.delay_s = gyro.delay_s;

  const double var_gyro = filtered_noise_variance(
      g.V, gyro.filtered, ref.rest, ref.input.gyro_lsb_V, white_noise_gain(sig.zplp, false));
  const SwingLineFits lines = fit_swing_lines(ref.omega_swing, gyro.filtered_aligned, ref.swing,
                                              sig.zplp.taps, ref.noise_variance, var_gyro);
  // Every method sees the line through the swing at the output filter's gain, none the scale
  // at DC and zero rate that the datasheet means.
  out.nonlinearity =
      zero_rate_scale(ref.omega_swing, lines.V, lines.least_squares.slope, lines.block_length);
  const PaperScale paper = paper_scale(
      opt.zero_rate_scale ? without_bend(gyro.filtered_aligned, sig.omega_dps, out.nonlinearity)
                          : gyro.filtered_aligned,
      zb, sig.omega_dps, opt.min_rate_dps, ref.swing);
  const HalfSwingFit half =
      fit_half_swings({gyro.filtered_aligned, gyro.raw_aligned, sig.angle_deg, sig.omega_dps,
                       clip.found() ? ref.swing.begin : 0},
                      ref.pendulum, zb, lines.least_squares.intercept, ref.fs_Hz, opt.min_rate_dps);
  const BendCorrections bend = opt.zero_rate_scale
                                   ? bend_corrections(out.nonlinearity, paper, half, ref)
                                   : BendCorrections{};
  // Each method carries the pot's share of the Kc it reports: the line's, or corrected to
  // zero rate that of the line and the cubic together.
  const PotSlopeUncertainty pot =
      opt.zero_rate_scale
          ? zero_rate_pot_slope_uncertainty(sig.pot, sig.angle_deg, sig.omega_dps, ref.swing,
                                            paper.pointwise.index, half, opt.pot_slope_rel_std,
                                            bend.weights)
          : pot_slope_uncertainty(sig.pot, sig.angle_deg, sig.omega_dps, ref.swing,
                                  paper.pointwise.index, half, opt.pot_slope_rel_std);
  record_fits(paper, lines, half, pot, out);
  out.zero_bias_swing_shift_V =
      swing_bias_shift(lines.V, ref.omega_swing, lines.least_squares, zb, ref.fs_Hz);

  const ZeroRateScale& z = out.nonlinearity;
  const ZeroRateBend bend_drawn{z.cubic_u_V, z.peak_rate_dps, z.beta_u / z.peak_rate_dps,
                                bend.weights.beta_integrated_dps2 / std::pow(z.peak_rate_dps, 3),
                                &bend.cubes};
  // ZB's own standard error, not the swing's bias distance from it (BootstrapInput says why).
  const BootstrapScales boot = bootstrap_scales(
      {g.name, ref.swing, ref.omega_swing, sig.angle_deg, sig.pot, paper, lines, half, pot,
       out.zero_bias.std_error_V, opt.zero_rate_scale ? &bend_drawn : nullptr},
      opt.seed, opt.bootstrap_replicates);
  out.integrated_block_length = boot.integrated_block_length;
  const Index n_sw = ref.swing.end - ref.swing.begin;
  out.residuals = analyze_residuals(lines.residual,
                                    (sig.angle_filtered_deg.segment(ref.swing.begin, n_sw).array() -
                                     ref.pendulum.pendulum.equilibrium_deg)
                                        .matrix(),
                                    ref.omega_swing);
  out.output_filter = estimate_output_filter(out.delay_s, ref.pendulum.pendulum.damped_period_s);
  out.pivot_axis_sign = g.pivot_axis_sign;
  report_scales(boot, bend, g.pivot_axis_sign, out);
  // The swing's white noise, not the rest's: the rest sits at one place within an ADC code.
  out.cramer_rao = cramer_rao_kc(
      ref.omega_swing,
      std::sqrt(rounded_noise(g.V, ref.rest.windows, ref.input.gyro_lsb_V).swing_variance),
      out.least_squares.value);
  out.cramer_rao.reported_at_zero_rate = opt.zero_rate_scale;
  out.uncertainty_budget = budget_of(g, ref, boot, pot, bend, out);
  anharmonic_scale(g, gyro, zb, var_gyro, ref, lines.least_squares.slope, out);
  out.verdict = judge(out.least_squares, out.zero_bias_V, out.datasheet);
  out.V_filtered = std::move(gyro.filtered);
  return out;
}

// The swing after the last clipped sample and the reach of the filters and the delay
// alignment that would smear it; InputError when less than 2 s of swing is left.
Swing unclipped_swing(const Reference& ref, Clipping& clip) {
  const auto margin = ref.signals.kernel_half +
                      static_cast<Index>(std::ceil(ref.options.max_delay_s * ref.fs_Hz)) + 1;
  Swing sw = ref.swing;
  sw.begin = std::max(sw.begin, clip.last + margin);
  clip.excluded = std::min(sw.begin, sw.end) - ref.swing.begin;
  if (sw.end - sw.begin < static_cast<Index>(2.0 * ref.fs_Hz)) {
    throw core::InputError("the gyro is clipped (" + clip.reason +
                           ") and less than 2 s of unclipped swing is left to calibrate on");
  }
  return sw;
}

// Clipped samples are left out of every fit: the swing starts after the last of them (the
// swing decays, so the later swings are clean).
GyroCalibration calibrate_gyro(const GyroSignal& g, const Reference& ref) {
  Clipping clip = detect_clipping(g.V, ref.input.gyro_lsb_V);
  if (!clip.found()) return calibrate_gyro_on(g, ref, clip);
  const Swing sw = unclipped_swing(ref, clip);
  const VectorXd omega = ref.signals.omega_dps.segment(sw.begin, sw.end - sw.begin);
  const Reference clean{ref.input,    ref.options,        ref.fs_Hz, ref.signals,      ref.rest, sw,
                        ref.pendulum, ref.noise_variance, omega,     ref.angle_lsb_deg};
  return calibrate_gyro_on(g, clean, clip);
}

CalibrationResult reference_result(const CalibrationInput& in, double fs,
                                   const ReferenceSignals& sig, const Swing& sw,
                                   const PendulumFit& pend) {
  CalibrationResult res;
  res.sample_rate_Hz = fs;
  res.t_s = in.t_s;
  res.pot = sig.pot;
  res.angle_deg = sig.angle_deg;
  res.zplp = sig.zplp;
  res.omega_dps = sig.omega_dps;
  res.rest_periods = in.rest_periods;
  res.peak_rate_dps = sw.peak_rate_dps;
  res.swing_begin = sw.begin;
  res.swing_end = sw.end;
  res.pendulum = pend.pendulum;
  res.release_t_s = pend.release_t_s;
  res.release_estimated = pend.release_estimated;
  res.release_angle_deg = pend.release_angle_deg;
  res.model_angle_deg = pend.model_angle_deg;
  return res;
}

// The recording with the encoder's angle in place of the pot's: a line of exact scale (1 "V"
// per degree), its step the count's, and no slope uncertainty to carry.
EncoderCalibration calibrate_against_encoder(const CalibrationInput& in,
                                             const CalibrationOptions& opt) {
  const EncoderCounts& enc = *in.encoder;
  if (!(enc.counts_per_rev > 0))
    throw core::InputError("the encoder's counts_per_rev must be above 0");
  if (enc.counts.size() != in.t_s.size()) {
    throw core::InputError("the encoder's counts and the time differ in length");
  }
  require_finite(enc.counts, "encoder");
  const double step_deg = 360.0 / static_cast<double>(enc.counts_per_rev);
  CalibrationInput by_encoder = in;
  by_encoder.encoder.reset();
  by_encoder.pot_V = (enc.counts.array() + 0.5) * step_deg;
  by_encoder.pot_static.reset();
  by_encoder.pot_given = pot_fit_from_line(1.0, 0.0);
  by_encoder.pot_lsb_V = step_deg;
  by_encoder.reference_is_encoder = true;
  by_encoder.reference_eccentricity_arcsec = enc.eccentricity_arcsec;
  // The disc's scale is exact, but its stated once-per-turn error A reads a swing of tens of
  // degrees scaled by 1 + A cos(phase), the phase unknown: every method's interval carries
  // its standard deviation A / sqrt(2) as the reference's scale uncertainty (one recording
  // cannot see it; the budget's eccentricity line is the same number).
  CalibrationOptions exact = opt;
  exact.pot_slope_rel_std = enc.eccentricity_arcsec ? *enc.eccentricity_arcsec * core::kPi /
                                                          (180.0 * 3600.0) / std::sqrt(2.0)
                                                    : 0.0;
  CalibrationResult r = calibrate(by_encoder, exact);
  EncoderCalibration out;
  out.counts_per_rev = enc.counts_per_rev;
  out.count_step_deg = step_deg;
  out.pendulum = r.pendulum;
  out.peak_rate_dps = r.peak_rate_dps;
  out.swing_begin = r.swing_begin;
  out.swing_end = r.swing_end;
  out.gyros = std::move(r.gyros);
  return out;
}

}  // namespace

CalibrationResult calibrate(const CalibrationInput& in, const CalibrationOptions& opt) {
  check_input(in, opt);
  const double fs = uniform_sample_rate_Hz(in.t_s);
  const ReferenceSignals sig = reference_signals(in, opt, fs);
  const RestSamples rest = rest_samples(in, sig.omega_dps, sig.kernel_half, opt.min_rate_dps);
  const Swing sw = detect_swing(sig.omega_dps, rest.at_rest, sig.kernel_half, fs, opt.min_rate_dps);
  const PendulumFit pend = fit_pendulum(
      {in.t_s, sig.angle_deg, sig.angle_filtered_deg, sig.omega_dps}, sw, rest, in.release_t_s);
  const double pot_lsb_deg = in.pot_lsb_V * std::abs(1.0 / sig.pot.slope_V_per_deg);
  const double var_ref = filtered_noise_variance(sig.angle_deg, sig.omega_dps, rest, pot_lsb_deg,
                                                 white_noise_gain(sig.zplp, true));
  const VectorXd omega_swing = sig.omega_dps.segment(sw.begin, sw.end - sw.begin);
  const Reference ref{in, opt, fs, sig, rest, sw, pend, var_ref, omega_swing, pot_lsb_deg};
  CalibrationResult res = reference_result(in, fs, sig, sw, pend);
  for (const auto& g : in.gyros) res.gyros.push_back(calibrate_gyro(g, ref));
  if (in.encoder) {
    res.encoder = calibrate_against_encoder(in, opt);
    for (std::size_t i = 0; i < res.gyros.size(); ++i) {
      res.combined.push_back(combine_references(
          {reference_scale("potentiometer", res.gyros[i].uncertainty_budget),
           reference_scale("encoder", res.encoder->gyros[i].uncertainty_budget)}));
    }
  }
  return res;
}

}  // namespace gyrorig::calib

namespace gyrorig::calib {

std::optional<SwingBeyondTable> swing_beyond_table(const CalibrationResult& r,
                                                   double tolerance_deg) {
  const Eigen::Index n = r.swing_end - r.swing_begin;
  if (!r.pot.from_table || n <= 0 || r.swing_begin < 0 || r.swing_end > r.angle_deg.size()) {
    return std::nullopt;
  }
  const auto swing = r.angle_deg.segment(r.swing_begin, n);
  SwingBeyondTable b{swing.minCoeff(), swing.maxCoeff(), r.pot.angle_min_deg, r.pot.angle_max_deg};
  if (b.swing_min_deg >= b.table_min_deg - tolerance_deg &&
      b.swing_max_deg <= b.table_max_deg + tolerance_deg) {
    return std::nullopt;
  }
  return b;
}

}  // namespace gyrorig::calib
