#include "gyrorig/io/truth_files.hpp"

#include <cmath>
#include <stdexcept>

#include "gyrorig/core/units.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/sensors/encoder.hpp"
#include "gyrorig/sensors/expected_calibration.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "json_write.hpp"

namespace gyrorig::io {

using namespace detail;
using core::kDegPerRad;
using nlohmann::json;
using sensors::ChannelKind;

namespace {

json pot_truth(const scene::Scene& scene, double rate_Hz) {
  const auto& s = scene.sensors;
  const sensors::Potentiometer pot(s.potentiometer, s.opamp, rate_Hz);
  const sensors::PotStaticExpectation e = sensors::expected_pot_static(pot, s.pot_static);
  json table = json::array();
  for (std::size_t i = 0; i < e.angles_deg.size(); ++i) {
    table.push_back({{"angle_deg", e.angles_deg[i]}, {"V", e.V[i]}});
  }
  json out = truth_fields(s.potentiometer);
  out["opamp"] = truth_fields(s.opamp);
  out.update({
      {"kind", "potentiometer"},
      {"linearity_shape", "P3(x), x = (theta + offset) / (travel / 2), clamped to the track"},
      {"V_at_zero_deg", e.V_at_zero},
      {"slope_V_per_deg_at_zero", e.slope_V_per_deg_at_zero},
      {"static_fit_slope_V_per_deg", e.fit_slope_V_per_deg},
      {"static_fit_intercept_V", e.fit_intercept_V},
      {"static_table", table},
  });
  return out;
}

json gyro_truth(const scene::Scene& scene, const GyroTruth& t, double rate_Hz) {
  const auto& b = scene.sensors.board;
  const sensors::RateGyro g(b, t.index, rate_Hz);
  const auto& a = g.axis();
  json out = truth_fields(a);
  out.update({
      {"kind", "gyro"},
      {"board", b.name},
      {"part", b.gyro.part},
      {"axis", kAxis[a.sense_axis]},
      {"misalignment_deg", vec3(b.gyro.misalignment_deg)},
      {"sensing_vector_I", vec3(g.sensing_vector())},
      {"pivot_scale_V_per_dps", t.pivot_scale_V_per_dps},
      {"pivot_scale_at_reference_V_per_dps", t.pivot_scale_at_reference_V_per_dps},
      {"swing_temperature_C", t.swing_temperature_C},
      {"rest_drift_mean_dps", t.rest_drift_mean_dps},
      {"drift_mean_dps", t.drift_mean_dps},
      {"rest_zero_rate_V", t.rest_zero_rate_V},
  });
  return out;
}

json accel_truth(const scene::Scene& scene, int index, double rate_Hz) {
  const auto& b = scene.sensors.board;
  const sensors::Accelerometer acc(b, index, rate_Hz);
  const auto& a = acc.axis();
  json out = truth_fields(a);
  out.update({
      {"kind", "accelerometer"},
      {"board", b.name},
      {"part", b.accel.part},
      {"axis", kAxis[a.sense_axis]},
      {"misalignment_deg", vec3(b.accel.misalignment_deg)},
      {"sensing_vector_I", vec3(acc.sensing_vector())},
  });
  return out;
}

// The encoder as built, and what its decoder missed (0 below its count frequency).
json encoder_truth(const sensors::EncoderSpec& spec, const sensors::EncoderSamples& samples) {
  const sensors::Encoder e(spec);
  json out = truth_fields(spec);
  // Infinity (no limit, sensors.ideal) has no JSON number: null, as recording.json writes it.
  if (!std::isfinite(spec.max_count_frequency_Hz)) out["max_count_frequency_Hz"] = nullptr;
  long flagged = 0;
  for (const auto f : samples.overspeed) flagged += f;
  out.update({{"kind", "encoder"},
              {"counts_per_rev", e.counts_per_rev()},
              {"count_step_deg", e.count_step_rad() * kDegPerRad},
              {"missed_counts", samples.missed_counts},
              {"overspeed_samples", flagged},
              {"peak_line_frequency_Hz", samples.peak_line_frequency_Hz}});
  return out;
}

const GyroTruth& gyro_truth_of(const std::vector<GyroTruth>& gyros, const std::string& name) {
  for (const auto& g : gyros) {
    if (g.name == name) return g;
  }
  throw std::logic_error("no gyro truth for channel " + name);
}

const char* const kTruthColumns[] = {"t_s",         "theta_deg",  "omega_dps",  "alpha_dps2",
                                     "imu_wx_dps",  "imu_wy_dps", "imu_wz_dps", "imu_fx_m_s2",
                                     "imu_fy_m_s2", "imu_fz_m_s2"};

}  // namespace

std::string truth_csv(const sim::TruthTrace& t) {
  std::string out;
  for (const char* c : kTruthColumns) out.append(out.empty() ? "" : ",").append(c);
  out += '\n';
  out.reserve(out.size() + t.size() * 10 * 18);
  // Adding 0.0 turns -0 into 0, so a value at rest reads the same whatever its sign history.
  const auto deg = [](double rad) { return rad * kDegPerRad + 0.0; };
  for (std::size_t k = 0; k < t.size(); ++k) {
    const auto& w = t.imu_w_I_rad_s[k];
    const auto& f = t.imu_f_I_m_s2[k];
    const double row[] = {t.t_s[k],
                          deg(t.theta_rad[k]),
                          deg(t.omega_rad_s[k]),
                          deg(t.alpha_rad_s2[k]),
                          deg(w[0]),
                          deg(w[1]),
                          deg(w[2]),
                          f[0] + 0.0,
                          f[1] + 0.0,
                          f[2] + 0.0};
    for (std::size_t i = 0; i < std::size(row); ++i) {
      if (i > 0) out += ',';
      // 10 significant digits (printf's %.10g): far below any sensor's resolution, and
      // stable text; to_chars writes it without fmt's per-call parsing of the format.
      if (!std::isfinite(row[i])) non_finite_sample(kTruthCsv, kTruthColumns[i], k, row[i]);
      append_number(out, row[i], 10);
    }
    out += '\n';
  }
  return out;
}

json sensors_truth_json(const scene::Scene& scene, const sensors::SuiteRecording& rec,
                        const std::vector<sensors::PotStaticRow>& rows,
                        const std::vector<GyroTruth>& gyros, double rate_Hz) {
  const auto& s = scene.sensors;
  json truth = json::object();
  for (std::size_t i = 0; i < rec.channels.size(); ++i) {
    const auto& c = rec.channels[i];
    if (c.kind == ChannelKind::kPotentiometer) {
      truth[c.name] = pot_truth(scene, rate_Hz);
    } else if (c.kind == ChannelKind::kGyro) {
      truth[c.name] = gyro_truth(scene, gyro_truth_of(gyros, c.name), rate_Hz);
    } else {
      truth[c.name] = accel_truth(scene, c.index, rate_Hz);
    }
    truth[c.name]["mux_slot"] = c.slot;
  }
  truth["logger"] = truth_fields(s.logger);
  truth["logger"].update({{"kind", "logger"}, {"lsb_V", rec.lsb_V}});
  truth["board"] = truth_fields(s.board);
  truth["board"]["kind"] = "board";
  json holds = json::array();
  for (const auto& row : rows) {
    holds.push_back({{"trial", row.trial},
                     {"angle_deg", row.angle_deg},
                     {"true_angle_deg", row.true_angle_deg}});
  }
  truth["pot_static"] = truth_fields(s.pot_static);
  truth["pot_static"].update({{"kind", "pot_static"}, {"holds", holds}});
  if (s.encoder && rec.encoder) truth["encoder"] = encoder_truth(*s.encoder, *rec.encoder);
  return truth;
}

json truth_json(const scene::Scene& scene, const sim::TruthTrace& trace, double truth_rate_Hz,
                const sim::RigConstants& constants, const SecondOrderComparison& second_order,
                json sensors) {
  const sim::RigConstants& c = constants;
  const SecondOrderComparison& so = second_order;
  return {
      {"format", kTruthFormat},
      {"scene", scene.name},
      {"scene_file", scene.file},
      {"seed", scene.seed},
      {"release_deg", scene.trial.release_deg},
      {"release_t_s", trace.release_t_s},
      {"duration_s", trace.t_s.empty() ? 0.0 : trace.t_s.back()},
      {"stop_t_s", trace.stop_t_s},
      {"stopped_by_amplitude", trace.stopped_by_amplitude},
      {"internal_rate_Hz", trace.rate_Hz},
      {"truth_rate_Hz", truth_rate_Hz},
      {"mass_kg", c.mass_kg},
      {"com_distance_m", c.com_distance_m},
      {"inertia_pivot_kg_m2", c.inertia_pivot_kg_m2},
      {"gravity_effective_m_s2", c.gravity_effective_m_s2},
      {"omega_n_rad_s", c.omega_n_rad_s},
      {"zeta", c.zeta},
      {"damped_period_s", c.damped_period_s},
      {"rest_angle_deg", c.rest_angle_deg},
      {"second_order_model",
       {{"omega_n_rad_s", so.omega_n_rad_s},
        {"zeta", so.zeta},
        {"damped_period_s", so.damped_period_s},
        {"compared_first_s", so.compared_first_s},
        {"theta_rms_error_first_deg", so.theta_rms_error_first_deg},
        {"theta_max_error_first_deg", so.theta_max_error_first_deg},
        {"theta_max_error_deg", so.theta_max_error_deg}}},
      {"sensors", std::move(sensors)},
      {"resolved_scene_yaml", scene.resolved_yaml},
  };
}

}  // namespace gyrorig::io
