#include "gyrorig/campaign/run_campaign.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cmath>

#include "gyrorig/batch/parallel.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/pipeline/physics.hpp"
#include "gyrorig/pipeline/rate_table.hpp"
#include "gyrorig/sensors/sensors.hpp"
#include "gyrorig/sim/rate_table.hpp"

namespace gyrorig::campaign {

std::vector<TrialId> campaign_trials(const CampaignSpec& spec) {
  std::vector<TrialId> out;
  for (std::size_t s = 0; s < spec.sessions.size(); ++s) {
    for (std::size_t r = 0; r < spec.sessions[s].repeats; ++r) {
      for (std::size_t a = 0; a < spec.sessions[s].releases(); ++a) {
        out.push_back({out.size(), s, r, a});
      }
    }
  }
  return out;
}

namespace {

std::string seed_override(const batch::CaseSeeds& seeds) {
  return "seed=" + std::to_string(seeds.sensors);
}

// Every logged gyro, not only the one along the table's axis: the others' slopes are the
// cross-axis terms the misalignment matrix needs.
io::InputMapping every_gyro(const pipeline::SensorsResult& sensors) {
  io::InputMapping m;
  for (const auto& g : sensors.gyro_truth)
    m.gyros.push_back({g.name, g.name + "_V", {}, {}, {}, {}, {}});
  return m;
}

// The board's centre from the table's axis, in the board's frame: the platter's radial x
// (table_board_rotation's columns are the board's axes in the platter's frame); the height is
// along the axis and meets no centripetal force.
Eigen::Vector3d arm_board_m(const sim::RateTableSpec& table) {
  const auto r = sim::table_board_rotation(table);
  return table.radius_m * Eigen::Vector3d(r[0], r[1], r[2]);
}

std::vector<TableGyroFit> table_trial(const Session& session, const batch::CaseSeeds& seeds) {
  const scene::Scene sc = session_scene(session, 0, {seed_override(seeds)});
  const auto physics = pipeline::simulate_physics(sc);
  const pipeline::SensorsResult sensors = pipeline::record_sensors(sc, physics->motion, sc.seed);
  const pipeline::LoadedInputs li =
      pipeline::calibration_inputs(pipeline::lab_recording(sc, sensors), every_gyro(sensors));
  const pipeline::RateTableProfile profile =
      pipeline::rate_table_profile(sim::table_profile(*sc.table));
  const std::vector<pipeline::RateTableGyro> gyros =
      pipeline::calibrate_rate_table(li.input, profile);
  const int along = sim::table_axis_index(sc.table->sensitive_axis);
  const int sign = sim::table_axis_sign(sc.table->sensitive_axis);
  std::vector<calib::RateStepWindow> own = profile.steps;  // the rates in the gyro's own sign
  for (auto& w : own) w.rate_dps *= sign;
  std::vector<TableGyroFit> out;
  for (std::size_t k = 0; k < gyros.size(); ++k) {
    const io::GyroTruth& t = sensors.gyro_truth.at(k);
    const auto& axis = sc.sensors.board.gyro.axes.at(static_cast<std::size_t>(t.index));
    TableGyroFit f;
    f.channel = gyros[k].name;
    f.axis = axis.sense_axis;
    f.fit = *gyros[k].steps;
    f.truth_zero_rate_V = t.rest_zero_rate_V;
    f.truth_line_scale_V_per_dps = t.pivot_scale_V_per_dps;
    f.truth_axis = pipeline::sensor_figures_truth(axis, sc.sensors.board.gyro.misalignment_deg);
    if (axis.sense_axis == along) {
      f.truth_line_scale_V_per_dps =
          sign * pipeline::line_scale_truth_V_per_dps(sign * t.pivot_scale_V_per_dps, axis, own);
      f.figures = own_axis_figures(f.fit, sign);
      // The first segment is the rest before the first ramp (sim::table_profile).
      add_rest_noise(*f.figures, li.input.t_s, li.input.gyros.at(k).V,
                     sim::table_profile(*sc.table).segments.front().t1_s);
      f.truth_figures = pipeline::rate_figures_truth(
          axis, sc.sensors.board.gyro.misalignment_deg, own,
          {kCampaignPolynomialDegree, sign * t.pivot_scale_V_per_dps, arm_board_m(*sc.table)});
      f.truth_figures->angle_random_walk_as_logged_deg_per_rth =
          pipeline::logged_angle_random_walk_deg_per_rth(
              axis, sc.sensors.logger, sc.trial.internal_rate_Hz, t.pivot_scale_V_per_dps);
    }
    out.push_back(std::move(f));
  }
  return out;
}

TurnGyroFit turns_trial(const Session& session, const batch::CaseSeeds& seeds) {
  const scene::Scene sc = session_scene(session, 0, {seed_override(seeds)});
  const auto physics = pipeline::simulate_physics(sc);
  const pipeline::SensorsResult sensors = pipeline::record_sensors(sc, physics->motion, sc.seed);
  const int along = sim::table_axis_index(sc.table->sensitive_axis);
  const int sign = sim::table_axis_sign(sc.table->sensitive_axis);
  for (const io::GyroTruth& t : sensors.gyro_truth) {
    const auto& axis = sc.sensors.board.gyro.axes.at(static_cast<std::size_t>(t.index));
    if (axis.sense_axis != along) continue;
    io::InputMapping m;
    m.gyros.push_back({t.name, t.name + "_V", {}, {}, {}, {}, {}});
    const pipeline::LoadedInputs li =
        pipeline::calibration_inputs(pipeline::lab_recording(sc, sensors), m);
    const auto gyros = pipeline::calibrate_rate_table(
        li.input, pipeline::rate_table_profile(sim::table_profile(*sc.table)));
    TurnGyroFit f;
    f.channel = t.name;
    f.axis = along;
    f.fit = *gyros.at(0).turns;
    f.own_scale_V_per_dps = sign * f.fit.scale_V_per_dps.value;
    f.truth_position_scale_V_per_dps =
        pipeline::position_scale_truth_V_per_dps(sign * t.pivot_scale_V_per_dps, axis, *sc.table);
    return f;
  }
  throw core::InputError("the board logs no gyro along the table's axis");
}

pipeline::TruthComparison pendulum_trial(const CampaignSpec& spec, const Session& session,
                                         std::size_t release, const batch::CaseSeeds& seeds,
                                         pipeline::PhysicsCache* cache) {
  const scene::Scene sc = session_scene(session, release, {seed_override(seeds)});
  pipeline::TrialOptions o;
  o.calibration = spec.calibration;
  o.calibration.seed = seeds.calibration;
  o.cache = cache;
  return *pipeline::run_trial(sc, o).comparison;
}

TrialOutcome run_one(const CampaignSpec& spec, const TrialId& id, pipeline::PhysicsCache* cache) {
  const Session& s = spec.sessions.at(id.session);
  TrialOutcome out;
  out.id = id;
  out.seeds = batch::case_seeds(spec.seed, id.index);
  try {
    if (s.position_mode()) {
      out.turns = turns_trial(s, out.seeds);
    } else if (s.rig == Rig::kRateTable) {
      out.table = table_trial(s, out.seeds);
    } else {
      out.pendulum = pendulum_trial(spec, s, id.release, out.seeds, cache);
    }
  } catch (const core::InputError& e) {
    throw core::InputError(
        core::Where{spec.file, s.line, fmt::format("sessions[{}]", id.session)},
        fmt::format("{} (repeat {}, trial {}): {}", s.name, id.repeat + 1, id.index, e.what()));
  }
  return out;
}

}  // namespace

TrialOutcome run_campaign_trial(const CampaignSpec& spec, const TrialId& id) {
  return run_one(spec, id, nullptr);
}

std::vector<TrialOutcome> run_campaign(const CampaignSpec& spec, const RunOptions& options) {
  const std::vector<TrialId> ids = campaign_trials(spec);
  std::vector<TrialOutcome> out(ids.size());
  // A pendulum session's repeats of one release share its physics (the motion draws nothing).
  pipeline::PhysicsCache cache(8);
  std::atomic<std::size_t> done{0};
  batch::parallel_indexed(ids.size(), options.threads, [&](std::size_t k) {
    out[k] = run_one(spec, ids[k], &cache);
    const std::size_t n = ++done;
    if (options.on_done) options.on_done(n);
  });
  return out;
}

}  // namespace gyrorig::campaign
