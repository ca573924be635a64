#include "gyrorig/io/calibration_json.hpp"

#include <cmath>

#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/output_unit.hpp"

namespace gyrorig::io {

using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json estimate_json(const calib::Estimate& e) {
  json j;
  j["value"] = number_or_null(e.value);
  j["std_error"] = number_or_null(e.std_error);
  j["ci95"] = json::array({number_or_null(e.ci95_lo), number_or_null(e.ci95_hi)});
  j["uncertainty"] = e.uncertainty;
  j["dof"] = number_or_null(e.dof);
  return j;
}

namespace {

json window_json(const calib::TimeWindow& w) {
  return {{"start_s", w.start_s}, {"end_s", w.end_s}, {"what", w.what}};
}

// The self-calibration with no angle reference (calib/anharmonic.hpp): its Kc, or nulls and
// the reason it is absent, and what the period-amplitude fit saw.
json anharmonic_json(const calib::GyroCalibration& g) {
  const calib::AnharmonicFit& f = g.anharmonic_fit;
  json j = estimate_json(g.anharmonic);
  j["absent_reason"] = f.estimated ? json(nullptr) : json(f.absent_reason);
  j["half_swings"] = f.half_swings;
  const bool fitted = f.omega0_rad_s > 0.0;
  const auto fitted_or_null = [&](double v) { return fitted ? number_or_null(v) : json(nullptr); };
  j["omega0_rad_s"] = fitted_or_null(f.omega0_rad_s);
  j["omega0_std_error_rad_s"] = fitted_or_null(f.omega0_std_error_rad_s);
  j["amplitude_range_deg"] =
      json::array({fitted_or_null(f.amplitude_min_deg), fitted_or_null(f.amplitude_max_deg)});
  j["rate_offset_dps"] = fitted_or_null(f.rate_offset_dps);
  j["residual_rms_s"] = fitted_or_null(f.residual_rms_s);
  j["tau_crossings"] = fitted_or_null(f.tau_crossings);
  // The gyro's bend taken off its output first (at zero rate): by how much, and its share.
  j["bend"] = f.bend_corrected ? json{{"beta_per_V2", f.bend_beta_per_V2},
                                      {"kc_shift_pct", 100.0 * f.bend_shift_rel},
                                      {"std_pct", 100.0 * f.bend_rel_std}}
                               : json(nullptr);
  // The pivot's losses read from the spans' decay, and what their lengthening of the half
  // periods moved Kc by (its share is in std_error); without them, why (null when the fit was
  // not asked to model them).
  j["losses"] =
      f.losses_corrected
          ? json{{"zeta", number_or_null(f.loss_zeta)},
                 {"zeta_std_error", number_or_null(f.loss_zeta_std_error)},
                 {"coulomb_deg", number_or_null(f.loss_coulomb_deg)},
                 {"coulomb_std_error_deg", number_or_null(f.loss_coulomb_std_error_deg)},
                 {"drag_per_rad", number_or_null(f.loss_drag_per_rad)},
                 {"drag_std_error_per_rad", number_or_null(f.loss_drag_std_error_per_rad)},
                 {"kc_shift_pct", number_or_null(100.0 * f.losses_shift_rel)},
                 {"std_pct", number_or_null(100.0 * f.losses_rel_std)}}
          : json(nullptr);
  j["losses_absent_reason"] =
      f.losses_absent_reason.empty() ? json(nullptr) : json(f.losses_absent_reason);
  return j;
}

// Every method's Kc with what each adds: the keys under scale_V_per_dps.
json scales_json(const calib::GyroCalibration& g) {
  json sc;
  sc["histogram_mode"] = estimate_json(g.histogram_mode);
  sc["histogram_mode"]["pot_slope_rel_std"] = g.pot_slope_rel_std_pointwise;
  sc["histogram_mode"]["zero_bias_swing_shift_V"] = g.zero_bias_swing_shift_V;
  sc["least_squares"] = estimate_json(g.least_squares);
  sc["least_squares"]["zero_bias_V"] = g.least_squares_zero_bias_V;
  sc["least_squares"]["naive_std_error"] = number_or_null(g.least_squares_naive_std_error);
  sc["least_squares"]["pot_slope_rel_std"] = g.pot_slope_rel_std_swing;
  sc["total_least_squares"] = estimate_json(g.total_least_squares);
  sc["total_least_squares"]["noise_variance_ratio_V2_per_dps2"] = number_or_null(g.deming_lambda);
  sc["total_least_squares"]["pot_slope_rel_std"] = g.pot_slope_rel_std_swing;
  sc["integrated"] = estimate_json(g.integrated);
  sc["integrated"]["half_swings"] = g.n_half_swings;
  sc["integrated"]["zero_bias_offset_V"] = g.integrated_zero_bias_offset_V;
  sc["integrated"]["pot_slope_rel_std"] = g.pot_slope_rel_std_half_swings;
  sc["anharmonic"] = anharmonic_json(g);
  return sc;
}

// The gain correction every scale factor carries (docs/calibrate.md, output filter).
json output_filter_json(const calib::OutputFilter& of) {
  json filter = {{"filtered_channel", of.filtered_channel},
                 {"delay_s", of.delay_s},
                 {"swing_frequency_Hz", of.swing_frequency_Hz},
                 {"phase_deg", of.phase_deg},
                 {"gain_correction", of.gain_correction},
                 {"gain_correction_rel_std", of.gain_correction_rel_std},
                 {"gain_correction_range", {of.gain_correction_min, of.gain_correction_max}}};
  if (of.filtered_channel != "none") {
    filter["corner_Hz_if_first_order"] = of.corner_Hz_first_order;
    filter["corner_Hz_if_second_order_butterworth"] = of.corner_Hz_second_order;
  }
  return filter;
}

// The white-noise lower bound on Kc's spread from this recording (calib/cramer_rao.hpp): what
// no estimator on this swing can beat, beside which each method's spread over seeds reads as an
// efficiency (docs/calibrate.md, "Cramer-Rao bound").
json cramer_rao_json(const calib::CramerRaoBound& b) {
  return {{"kc_sd_V_per_dps", number_or_null(b.kc_sd_V_per_dps)},
          {"kc_sd_pct", number_or_null(100.0 * b.kc_sd_rel)},
          {"zero_rate_kc_sd_V_per_dps", number_or_null(b.zero_rate_kc_sd_V_per_dps)},
          {"zero_rate_kc_sd_pct", number_or_null(100.0 * b.zero_rate_kc_sd_rel)},
          {"reported_kc", b.reported_at_zero_rate ? "zero_rate" : "line"},
          {"noise_V", number_or_null(b.noise_V)},
          {"rate_rms_dps", number_or_null(b.rate_rms_dps)},
          {"samples", b.samples},
          {"assumes",
           "white gyro noise: its analog part fitted to the rest's ADC codes, and the "
           "rounding the swing adds (lsb^2 / 12); exact reference rate"}};
}

// The least-squares Kc's GUM budget (calib/uncertainty_budget.hpp): a line per source, then
// the combined and expanded uncertainty; an infinite dof (a Type B bound) is null.
json uncertainty_budget_json(const calib::UncertaintyBudget& b) {
  json lines = json::array();
  for (const auto& l : b.lines) {
    lines.push_back({{"source", l.source},
                     {"type", l.type},
                     {"distribution", l.distribution},
                     {"standard_uncertainty", number_or_null(l.standard_uncertainty)},
                     {"unit", l.unit},
                     {"sensitivity", number_or_null(l.sensitivity)},
                     {"contribution_V_per_dps", number_or_null(l.contribution_V_per_dps)},
                     {"contribution_pct",
                      number_or_null(100.0 * l.contribution_V_per_dps / std::abs(b.kc_V_per_dps))},
                     {"dof", number_or_null(l.dof)},
                     {"note", l.note}});
  }
  return {{"of", "least_squares"},
          {"kc_V_per_dps", number_or_null(b.kc_V_per_dps)},
          {"lines", lines},
          {"combined_V_per_dps", number_or_null(b.combined_V_per_dps)},
          {"combined_pct", number_or_null(100.0 * b.combined_V_per_dps / std::abs(b.kc_V_per_dps))},
          {"dof_effective", number_or_null(b.dof_effective)},
          {"coverage_factor", number_or_null(b.coverage_factor)},
          {"expanded_V_per_dps", number_or_null(b.expanded_V_per_dps)},
          {"dominant", b.dominant}};
}

// What the fits leave behind: the least-squares residual's terms and the paper's histogram.
void add_diagnostics_json(const calib::GyroCalibration& g, json& j) {
  json terms = json::object();
  for (const auto& t : g.residuals.terms) {
    terms[t.name] = {{"coefficient", t.coefficient}, {"peak_V", t.peak_V}, {"t_value", t.t_value}};
  }
  j["residuals"] = {{"rms_V", g.residuals.rms_V},
                    {"tau_samples", g.residuals.tau_samples},
                    {"explained_fraction", g.residuals.explained_fraction},
                    {"terms", terms}};
  const auto& h = g.histogram;
  j["histogram"] = {
      {"bin_rule", h.bin_rule},
      {"bin_width_V_per_dps", h.bin_width},
      {"edges_V_per_dps", std::vector<double>(h.edges.data(), h.edges.data() + h.edges.size())},
      {"counts", h.counts},
      {"outside", h.outside},
      {"samples", g.pointwise.kc_V_per_dps.size()},
      {"threshold_dps", g.pointwise.threshold_dps},
      {"mode_V_per_dps", g.histogram_mode.value}};
}

json gyro_json(const calib::GyroCalibration& g, const std::string& column,
               const calib::CalibrationOptions& opt) {
  json j;
  j["column"] = column;
  j["pivot_axis_sign"] = g.pivot_axis_sign;  // every Kc is about the chip's own axis
  const auto& s = g.datasheet;
  j["specification"] = {{"part", s.part},
                        {"nominal_scale_V_per_dps", number_or_null(s.nominal_scale_V_per_dps)},
                        {"scale_tolerance_pct", number_or_null(s.scale_tolerance_pct)},
                        {"nominal_zero_rate_V", number_or_null(s.nominal_zero_rate_V)},
                        {"full_scale_dps", number_or_null(s.full_scale_dps)}};
  json zb = estimate_json(g.zero_bias_V);
  zb["n_samples"] = g.zero_bias.n_samples;
  zb["std_V"] = g.zero_bias.std_V;
  zb["tau_samples"] = g.zero_bias.tau_samples;
  j["zero_bias_V"] = zb;
  j["scale_V_per_dps"] = scales_json(g);
  j["delay_s"] = g.delay_s;
  j["output_filter"] = output_filter_json(g.output_filter);
  const auto& nl = g.nonlinearity;
  j["nonlinearity"] = {{"cubic_V_per_dps3", nl.cubic_V_per_dps3},
                       {"cubic_t_value", nl.cubic_t_value},
                       {"line_slope_shift_pct", nl.slope_shift_pct},
                       {"zero_rate_correction", nl.correction.factor},
                       {"zero_rate_correction_rel_std", nl.correction.rel_std},
                       {"applied", opt.zero_rate_scale}};
  j["cramer_rao"] = cramer_rao_json(g.cramer_rao);
  j["uncertainty_budget"] = uncertainty_budget_json(g.uncertainty_budget);
  // Clipped samples (rails, rate saturation, ADC end codes), when any: how many, and how many
  // swing samples the fits left out for them (the swing before the last one). Absent
  // otherwise, so an unclipped recording's file is what it was.
  if (g.clipping.found()) {
    j["clipping"] = {{"clipped_samples", g.clipping.samples},
                     {"flat_top_runs", g.clipping.runs},
                     {"swing_samples_excluded", g.clipping.excluded},
                     {"reason", g.clipping.reason}};
  }
  j["bootstrap"] = {{"replicates", opt.bootstrap_replicates},
                    {"seed", opt.seed},
                    {"block_length_samples", g.block_length},
                    {"block_length_half_swings", g.integrated_block_length}};
  j["polarity"] = core::to_string(g.verdict.polarity);
  j["verdict"] = core::to_string(g.verdict.verdict);
  j["verdict_detail"] = {
      {"reason", g.verdict.reason},
      {"judged_on", calib::scale_method_name(g.verdict.method)},
      {"scale_deviation_pct", number_or_null(g.verdict.scale_deviation_pct)},
      {"zero_bias_deviation_V", number_or_null(g.verdict.zero_bias_deviation_V)},
      {"zero_bias_deviation_dps", number_or_null(g.verdict.zero_bias_deviation_dps)}};
  add_diagnostics_json(g, j);
  return j;
}

// The encoder as a second reference: what it is, and each gyro against it beside the pot's
// (gyros.<name>.encoder, a block of the same keys marked "reference": "encoder"). Absent
// without an encoder, so a pot-only recording's file is what it was.
void add_encoder_json(const CalibrationSources& li, const calib::EncoderCalibration& e,
                      const calib::CalibrationOptions& opt, json& j) {
  const auto& pe = e.pendulum;
  j["encoder"] = {{"column", li.encoder_column ? json(*li.encoder_column) : json(nullptr)},
                  {"counts_per_rev", e.counts_per_rev},
                  {"count_step_deg", e.count_step_deg},
                  {"angle", "(count + 1/2) * count_step_deg: the middle of the count's cell"},
                  {"omega_n_rad_s", pe.omega_n_rad_s},
                  {"zeta", pe.zeta},
                  {"equilibrium_deg", pe.equilibrium_deg},
                  {"peak_rate_dps", e.peak_rate_dps}};
  for (std::size_t k = 0; k < e.gyros.size(); ++k) {
    json block = gyro_json(e.gyros[k], li.gyro_columns[k], opt);
    block["reference"] = "encoder";
    j["gyros"][e.gyros[k].name]["encoder"] = std::move(block);
  }
}

// The least-squares Kc over every reference at once (gyros.<name>.all_references): the GLS
// mean, each reference's weight and parts, and every pair's agreement.
json combined_json(const calib::CombinedScale& c) {
  const std::vector<calib::ReferenceScale>& parts = c.references;
  if (!c.absent_reason.empty()) return {{"absent_reason", c.absent_reason}};
  json refs = json::array();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    refs.push_back({{"reference", parts[i].reference},
                    {"kc_V_per_dps", parts[i].kc_V_per_dps},
                    {"u_shared_V_per_dps", parts[i].u_shared_V_per_dps},
                    {"u_own_V_per_dps", parts[i].u_own_V_per_dps},
                    {"weight", c.weights[i]}});
  }
  json pairs = json::array();
  for (const auto& a : c.agreement) {
    pairs.push_back({{"references", {a.reference_a, a.reference_b}},
                     {"difference_V_per_dps", a.difference_V_per_dps},
                     {"u_difference_V_per_dps", a.u_difference_V_per_dps},
                     {"normalized_error", a.normalized_error},
                     {"disagree", a.disagree}});
  }
  return {{"method", "least_squares"},
          {"kc_V_per_dps", estimate_json(c.kc_V_per_dps)},
          {"references", refs},
          {"chi_square", c.chi_square},
          {"chi_square_dof", c.chi_square_dof},
          {"p_value", c.p_value},
          {"agreement", pairs},
          {"consistent", c.consistent}};
}

}  // namespace

namespace {

// The accelerometer's angles per hold and what the six faces gave (docs/formats.md).
json tilt_json(const calib::TiltReference& t) {
  return {{"angle_deg", t.angle_deg},
          {"angle_std_deg", t.angle_std_deg},
          {"in_plane_g", t.in_plane_g},
          {"zero_g_V", {t.zero_g_V[0], t.zero_g_V[1]}},
          {"noise_correlation_samples",
           {t.noise_correlation_samples[0], t.noise_correlation_samples[1]}},
          {"sensitivity_V_per_g",
           {{t.sensitivity_V_per_g(0, 0), t.sensitivity_V_per_g(0, 1)},
            {t.sensitivity_V_per_g(1, 0), t.sensitivity_V_per_g(1, 1)}}},
          {"scale_mismatch_pct", t.scale_mismatch_pct},
          {"angle_offset_deg", t.angle_offset_deg},
          {"minus_protractor_std_deg", t.minus_protractor_std_deg},
          {"systematic_terms", t.systematic_deg.cols()}};
}

// Only for a reference other than the protractor: the paper's calibration.json does not move.
void add_static_reference(json& pot, const calib::PotFit& p) {
  if (p.reference != "protractor") {
    pot["source"] = "pot_static table against the " + p.reference +
                    (p.reference == "both" ? " (protractor and accelerometer)" : "");
    pot["reference"] = p.reference;
    pot["slope_systematic_std_V_per_deg"] = p.slope_systematic_std_V_per_deg;
  }
  if (p.tilt) pot["accelerometer"] = tilt_json(*p.tilt);
}

// The pot's static calibration, with the reference its table was set by.
json pot_json(const calib::PotFit& p) {
  json pot = {
      {"slope_V_per_deg", p.slope_V_per_deg},
      {"offset_V", p.offset_V},
      {"r2", number_or_null(p.r2)},
      {"max_std_V", number_or_null(p.max_std_V)},
      {"slope_std_error_V_per_deg", p.slope_std_error_V_per_deg},
      {"residual_std_V", number_or_null(p.residual_std_V)},
      {"max_hold_std_V", number_or_null(p.max_hold_std_V)},
      {"nonlinearity_pct_fs", number_or_null(p.nonlinearity_pct_fs)},
      {"order", p.order},
      {"order_rule", p.order_rule},
      {"local_slope_at_zero_V_per_deg", p.coefficients.size() > 1 ? p.coefficients(1) : 0.0},
      {"coefficients_V",
       std::vector<double>(p.coefficients.data(), p.coefficients.data() + p.coefficients.size())},
      {"n_points", p.n_points},
      {"n_trials", p.n_trials},
      {"n_angles", p.n_angles},
      {"source", p.from_table ? "pot_static table" : "given slope and offset"}};
  add_static_reference(pot, p);
  return pot;
}

}  // namespace

json calibration_json(const CalibrationSources& li, const calib::CalibrationResult& r,
                      const calib::CalibrationOptions& opt) {
  json j;
  j["format"] = kCalibrationFormat;
  json inputs;
  inputs["recording"] = li.recording;
  inputs["metadata"] = li.metadata ? json(*li.metadata) : json(nullptr);
  inputs["pot_static"] = li.pot_static ? json(*li.pot_static) : json(nullptr);
  inputs["units"] = li.units;
  if (li.pot_units) inputs["pot_units"] = *li.pot_units;
  inputs["rows"] = li.rows;
  inputs["sample_rate_Hz"] = r.sample_rate_Hz;
  inputs["rest_periods"] = json::array();
  for (const auto& w : r.rest_periods) inputs["rest_periods"].push_back(window_json(w));
  j["inputs"] = inputs;
  j["options"] = {{"cutoff_Hz", opt.cutoff_Hz},
                  {"stop_Hz", opt.stop_Hz},
                  {"attenuation_dB", opt.attenuation_dB},
                  {"min_rate_dps", opt.min_rate_dps},
                  {"pot_order", opt.pot_order},
                  {"bootstrap_replicates", opt.bootstrap_replicates},
                  {"seed", opt.seed},
                  {"compensate_delay", opt.compensate_delay},
                  {"max_delay_s", opt.max_delay_s},
                  {"zero_rate_scale", opt.zero_rate_scale},
                  {"clock_tolerance_ppm", opt.clock_tolerance_ppm}};
  j["potentiometer"] = pot_json(r.pot);
  const auto& z = r.zplp;
  j["zplp"] = {{"window", "kaiser"},
               {"taps", z.taps},
               {"cutoff_Hz", z.cutoff_Hz},
               {"stop_Hz", z.stop_Hz},
               {"attenuation_dB", z.attenuation_dB},
               {"ideal_cutoff_Hz", z.ideal_cutoff_Hz},
               {"kaiser_beta", z.kaiser_beta},
               {"pad_length", z.pad_length},
               {"padding", "odd reflection"},
               {"passes", "forward and backward (zero phase, magnitude squared)"}};
  const auto& pe = r.pendulum;
  j["pendulum"] = {
      {"omega_n_rad_s", pe.omega_n_rad_s},
      {"zeta", pe.zeta},
      {"damped_period_s", pe.damped_period_s},
      {"log_decrement", pe.log_decrement},
      {"equilibrium_deg", pe.equilibrium_deg},
      {"release_angle_deg", r.release_angle_deg},
      {"release_t_s", r.release_t_s},
      {"release_estimated", r.release_estimated},
      {"turning_points", pe.n_peaks},
      {"zeta_per_cycle", pe.zeta_per_cycle},
      {"model_rms_error_deg", pe.model_rms_error_deg},
      {"model_rms_error_first_10s_deg", pe.model_rms_error_first_10s_deg},
      {"peak_rate_dps", r.peak_rate_dps},
      {"swing", {{"start_s", r.t_s(r.swing_begin)}, {"end_s", r.t_s(r.swing_end - 1)}}}};
  json gyros = json::object();
  for (std::size_t k = 0; k < r.gyros.size(); ++k) {
    gyros[r.gyros[k].name] = gyro_json(r.gyros[k], li.gyro_columns[k], opt);
  }
  j["gyros"] = gyros;
  if (r.encoder) add_encoder_json(li, *r.encoder, opt, j);
  for (std::size_t k = 0; k < r.combined.size(); ++k) {
    j["gyros"][r.gyros[k].name]["all_references"] = combined_json(r.combined[k]);
  }
  if (li.output_unit != "V") {
    j[kOutputUnitKey] = li.output_unit;
    rename_into_unit(j["gyros"], li.output_unit);
  }
  return j;
}

}  // namespace gyrorig::io
