#include "gyrorig/calib/uncertainty_budget.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gyrorig/calib/stats.hpp"
#include "gyrorig/core/error.hpp"
#include "message_format.hpp"

namespace gyrorig::calib {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
constexpr double kArcsecRad = kPi / (180.0 * 3600.0);

BudgetLine line(std::string source, std::string type, std::string distribution, double u,
                std::string unit, double c, double dof, std::string note) {
  BudgetLine l;
  l.source = std::move(source);
  l.type = std::move(type);
  l.distribution = std::move(distribution);
  l.standard_uncertainty = u;
  l.unit = std::move(unit);
  l.sensitivity = c;
  l.contribution_V_per_dps = std::abs(c) * u;
  l.dof = dof;
  l.note = std::move(note);
  return l;
}

BudgetLine absent(std::string source, std::string note) {
  return line(std::move(source), "B", "none", 0.0, "1", 0.0, kInf, std::move(note));
}

void check(const BudgetInput& in) {
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
  if (!std::isfinite(in.kc_V_per_dps) || in.kc_V_per_dps == 0.0)
    throw core::InputError("the uncertainty budget needs a finite, nonzero Kc");
  if (!(in.s_omega_dps2 > 0.0) || !std::isfinite(in.s_omega_dps2))
    throw core::InputError("the uncertainty budget needs a swing whose rate varies");
  for (double v : {in.s_alpha_dps2_per_s2, in.gyro_rest_variance_V2, in.gyro_lsb_V,
                   in.angle_rest_variance_deg2, in.angle_lsb_deg, in.swing_bootstrap_rel_variance,
                   in.reference_scale_rel_std, in.clock_tolerance_ppm, in.swing_frequency_Hz}) {
    if (bad(v)) throw core::InputError("the uncertainty budget's inputs must be finite and >= 0");
  }
  if (!(in.sample_rate_Hz > 0.0))
    throw core::InputError("the uncertainty budget needs a sample rate");
}

// The white noise's sensitivities. LS slope error from gyro noise e: sum (omega - mean) e /
// S_ww, sd sigma / sqrt(S_ww); from reference noise delta = eta' (eta the filtered angle noise):
// -Kc sum omega delta / S_ww = Kc sum alpha eta / S_ww by parts, sd Kc sigma_theta sqrt(S_aa) /
// S_ww (the zero-phase kernel has unit DC gain and alpha hardly changes over it). With the bend
// applied Kc is b = K - beta c of V = a + b omega + c omega^3, c = sum r e / sum r^2 with r
// orthogonal to omega: the gyro's noise adds beta^2 / sum r^2, the reference's reaches c as
// Kc sum r' eta / sum r^2, and that part and the line's are not orthogonal.
struct White {
  double u_gyro2 = 0.0, u_ref2 = 0.0;  // the scatter at rest, V^2 and deg^2 (steps included)
  double c_gyro_line = 0.0, c_ref_line = 0.0;  // through the line alone
  double c_gyro = 0.0, c_ref = 0.0;            // through the reported Kc
  // The variance the white noise adds to Kc through the cubic, (V/(deg/s))^2: in the bend's
  // bootstrap draw.
  double via_cubic_V2_per_dps2() const {
    return u_gyro2 * (c_gyro * c_gyro - c_gyro_line * c_gyro_line) +
           u_ref2 * (c_ref * c_ref - c_ref_line * c_ref_line);
  }
};

White white_of(const BudgetInput& in) {
  const double kc = std::abs(in.kc_V_per_dps);
  White w;
  w.u_gyro2 = std::max(in.gyro_rest_variance_V2, in.gyro_lsb_V * in.gyro_lsb_V / 12.0);
  w.u_ref2 = std::max(in.angle_rest_variance_deg2, in.angle_lsb_deg * in.angle_lsb_deg / 12.0);
  w.c_gyro_line = w.c_gyro = 1.0 / std::sqrt(in.s_omega_dps2);
  w.c_ref_line = w.c_ref = kc * std::sqrt(in.s_alpha_dps2_per_s2) / in.s_omega_dps2;
  if (in.bend_applied && in.s_cubic_resid_dps6 > 0.0) {
    const double S = in.s_omega_dps2, R = in.s_cubic_resid_dps6, b = in.beta_dps2;
    w.c_gyro = std::sqrt(1.0 / S + b * b / R);
    w.c_ref =
        kc * std::sqrt(std::max(0.0, in.s_alpha_dps2_per_s2 / (S * S) -
                                         2.0 * b * in.s_alpha_cubic_rate_dps4_per_s2 / (S * R) +
                                         b * b * in.s_cubic_rate_dps6_per_s2 / (R * R)));
  }
  return w;
}

// The swing's noise: white gyro and reference noise and their ADC steps, from the rest
// periods, then whatever more the swing's bootstrap saw (noise that wanders over the swing).
void noise_lines(const BudgetInput& in, const White& w, std::vector<BudgetLine>& out) {
  const double kc = std::abs(in.kc_V_per_dps);
  const double q_g = in.gyro_lsb_V * in.gyro_lsb_V / 12.0;
  const double q_a = in.angle_lsb_deg * in.angle_lsb_deg / 12.0;
  const char* through = in.bend_applied ? " and through the cubic times beta" : "";
  out.push_back(line("gyro_noise", "A", "normal",
                     std::sqrt(std::max(0.0, in.gyro_rest_variance_V2 - q_g)), "V", w.c_gyro,
                     in.gyro_rest_dof,
                     std::string("the raw gyro's scatter at rest less its ADC step, white; "
                                 "through 1/sqrt(sum (omega - mean)^2)") +
                         through));
  out.push_back(line("reference_noise", "A", "normal",
                     std::sqrt(std::max(0.0, in.angle_rest_variance_deg2 - q_a)), "deg", w.c_ref,
                     in.angle_rest_dof,
                     std::string("the reference angle's scatter at rest less its step, white; "
                                 "through Kc sqrt(sum alpha^2) / sum (omega - mean)^2") +
                         through));
  out.push_back(line("gyro_quantisation", "B", "rectangular", std::sqrt(q_g), "V", w.c_gyro, kInf,
                     "the gyro output's step (an ADC code, or a digital gyro's LSB) / sqrt(12)"));
  out.push_back(line("reference_quantisation", "B", "rectangular", std::sqrt(q_a), "deg", w.c_ref,
                     kInf, "the reference's step (ADC code or encoder count) / sqrt(12)"));
  // The bootstrap's swing variance holds the white noise's share through the line; its share
  // through the cubic is in the bend's draw, which correction_lines takes it out of.
  const double white_rel2 =
      (w.u_gyro2 * w.c_gyro_line * w.c_gyro_line + w.u_ref2 * w.c_ref_line * w.c_ref_line) /
      (kc * kc);
  const double excess = std::max(0.0, in.swing_bootstrap_rel_variance - white_rel2);
  out.push_back(line("gyro_noise_wander", "A", "normal", std::sqrt(excess), "1", kc,
                     in.swing_bootstrap_dof,
                     "the swing bootstrap's variance beyond the white lines above: bias "
                     "instability, rate random walk, anything that wanders over the swing"));
}

void reference_lines(const BudgetInput& in, std::vector<BudgetLine>& out) {
  const double kc = std::abs(in.kc_V_per_dps);
  if (in.reference_is_encoder) {
    out.push_back(absent("reference_scale", "exact: the encoder's counts per revolution"));
  } else {
    out.push_back(line("reference_scale", "A", "normal", in.reference_scale_rel_std, "1", kc,
                       in.reference_scale_dof > 0.0 ? in.reference_scale_dof : kInf,
                       in.reference_scale_note));
  }
  if (!in.reference_is_encoder) {
    out.push_back(absent("eccentricity", "no encoder"));
  } else if (!in.eccentricity_arcsec) {
    out.push_back(absent("eccentricity",
                         "not stated (recording.json's encoder "
                         "eccentricity_arcsec): not in the budget"));
  } else {
    // A sin(theta + phi) over a swing of tens of degrees reads theta scaled by 1 + A cos(phi):
    // the phase unknown, cos(phi) is arcsine-distributed with standard deviation 1/sqrt(2).
    out.push_back(line("eccentricity", "B", "arcsine",
                       *in.eccentricity_arcsec * kArcsecRad / std::sqrt(2.0), "1", kc, kInf,
                       "the stated once-per-turn error A, phase unknown: A / sqrt(2)"));
  }
}

void correction_lines(const BudgetInput& in, const White& w, std::vector<BudgetLine>& out) {
  const double kc = std::abs(in.kc_V_per_dps);
  out.push_back(line("bandwidth_correction", "B",
                     in.output_filter.min < in.output_filter.max ? "rectangular" : "none",
                     in.output_filter.rel_std, "1", kc, kInf,
                     "the output filter's gain at the swing, between a single pole's and 1"));
  if (in.bend_applied) {
    const double rest2 = in.bend.rel_std * in.bend.rel_std - w.via_cubic_V2_per_dps2() / (kc * kc);
    out.push_back(line("bend", "A", "normal", std::sqrt(std::max(0.0, rest2)), "1", kc,
                       in.swing_bootstrap_dof,
                       "the cubic refitted on each least-squares replicate, times the line's "
                       "beta: its share of the bootstrap less the white lines' share through "
                       "it"));
  } else {
    out.push_back(absent("bend", "not applied: Kc is the line's slope over this swing, " +
                                     num(in.bend_shift_pct, "%.4f") +
                                     " % above the scale at zero rate (zero_rate_scale)"));
  }
  const std::string whose =
      in.clock_fit_rel_std ? "the camera's clock, which timed the logger's," : "the logger's clock";
  out.push_back(line("clock", "B", "rectangular", in.clock_tolerance_ppm * 1e-6 / std::sqrt(3.0),
                     "1", kc, kInf,
                     whose + " within +-" + num(in.clock_tolerance_ppm, "%.1f") +
                         " ppm (clock_tolerance_ppm): every reference rate reads as much off"));
  if (in.clock_fit_rel_std) {
    out.push_back(line("clock_fit", "A", "normal", *in.clock_fit_rel_std, "1", kc, in.clock_fit_dof,
                       "the logger's rate against the camera's frame times: the fit's "
                       "standard error (logger_clock)"));
  }
  // The delay is where the correlation peaks, so Kc is first-order insensitive to a residual
  // lag d: the line of omega(t - d) on omega(t) has the slope cos(2 pi f d) ~ 1 - (2 pi f d)^2/2.
  // Assumed: within +-0.05 sample, rectangular; the parabola-refined peak finds a shifted copy
  // to 0.01 sample (tests/calib_delay_test.cpp), and the noise's share is far below that.
  const double u_d = 0.05 / (in.sample_rate_Hz * std::sqrt(3.0));
  const double w_swing = 2.0 * kPi * in.swing_frequency_Hz;
  out.push_back(line("delay", "B", "rectangular", u_d, "s", kc * w_swing * w_swing * u_d / 2.0,
                     kInf,
                     "a residual lag within +-0.05 sample (assumed), second order: "
                     "Kc (2 pi f u_d)^2 / 2"));
  out.push_back(absent("level",
                       "rotation about the pivot is what the reference and the gyro "
                       "both measure; the platform's level moves only the equilibrium "
                       "and omega_n"));
}

}  // namespace

namespace {

// The derivative the reference's noise goes through: central differences, one-sided at the ends.
double rate_of(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Index i, double fs_Hz) {
  const Eigen::Index n = x.size();
  return i == 0       ? (x(1) - x(0)) * fs_Hz
         : i == n - 1 ? (x(n - 1) - x(n - 2)) * fs_Hz
                      : (x(i + 1) - x(i - 1)) * fs_Hz / 2.0;
}

}  // namespace

SwingMoments swing_moments(const Eigen::Ref<const Eigen::VectorXd>& w, double fs_Hz) {
  SwingMoments m;
  const Eigen::Index n = w.size();
  if (n < 3) return m;
  const Eigen::ArrayXd wc = w.array() - w.mean();
  m.s_omega_dps2 = wc.square().sum();
  const Eigen::ArrayXd w3 = w.array().cube();
  const Eigen::ArrayXd w3c = w3 - w3.mean();
  if (m.s_omega_dps2 > 0.0) m.beta_dps2 = (wc * w3c).sum() / m.s_omega_dps2;
  const Eigen::VectorXd r = (w3c - m.beta_dps2 * wc).matrix();
  m.s_cubic_resid_dps6 = r.squaredNorm();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a = rate_of(w, i, fs_Hz), ra = rate_of(r, i, fs_Hz);
    m.s_alpha_dps2_per_s2 += a * a;
    m.s_cubic_rate_dps6_per_s2 += ra * ra;
    m.s_alpha_cubic_rate_dps4_per_s2 += a * ra;
  }
  return m;
}

UncertaintyBudget uncertainty_budget(const BudgetInput& in) {
  check(in);
  UncertaintyBudget b;
  b.kc_V_per_dps = in.kc_V_per_dps;
  const White w = white_of(in);
  noise_lines(in, w, b.lines);
  reference_lines(in, b.lines);
  correction_lines(in, w, b.lines);
  double var = 0.0, ws = 0.0, largest = -1.0;
  for (const BudgetLine& l : b.lines) {
    const double u2 = l.contribution_V_per_dps * l.contribution_V_per_dps;
    var += u2;
    if (std::isfinite(l.dof) && l.dof > 0.0) ws += u2 * u2 / l.dof;
    if (l.contribution_V_per_dps > largest) {
      largest = l.contribution_V_per_dps;
      b.dominant = l.source;
    }
  }
  b.combined_V_per_dps = std::sqrt(var);
  b.dof_effective = ws > 0.0 ? var * var / ws : kInf;
  b.coverage_factor = student_t95(b.dof_effective);
  b.expanded_V_per_dps = b.coverage_factor * b.combined_V_per_dps;
  return b;
}

}  // namespace gyrorig::calib
