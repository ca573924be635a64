// The rate table's calibration of a recording (docs/campaigns.md).
#include "gyrorig/pipeline/rate_table.hpp"

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/rate_table_files.hpp"

namespace gyrorig::pipeline {

namespace fs = std::filesystem;

std::optional<RateTableProfile> load_rate_table_profile(const fs::path& dir) {
  const fs::path steps = dir / io::kRateStepsCsv, turns = dir / io::kRateTurnsCsv;
  std::error_code ec;
  const bool has_steps = fs::exists(steps, ec), has_turns = fs::exists(turns, ec);
  if (!has_steps && !has_turns) return std::nullopt;
  if (has_steps && has_turns) {
    throw core::InputError(dir.string() + ": both " + io::kRateStepsCsv + " and " +
                           io::kRateTurnsCsv + "; a recording is in rate or position mode");
  }
  RateTableProfile p;
  if (has_steps) {
    p.steps = io::read_rate_steps(steps);
    p.files.push_back(steps);
  } else {
    p.turns = io::read_rate_turns(turns);
    p.files.push_back(turns);
  }
  return p;
}

RateTableProfile rate_table_profile(const sim::TableProfile& profile) {
  RateTableProfile p;
  p.steps = io::step_windows(profile);
  p.turns = io::turn_windows(profile);
  return p;
}

namespace {

// The recording outside every move: the table at rest.
std::vector<calib::RateStepWindow> rests_between(const Eigen::VectorXd& t_s,
                                                 const std::vector<calib::TurnWindow>& moves) {
  std::vector<calib::RateStepWindow> out;
  double start = t_s.size() ? t_s(0) : 0.0;
  for (const auto& m : moves) {
    if (m.t0_s > start) out.push_back({0.0, start, m.t0_s});
    start = m.t1_s;
  }
  if (t_s.size() && t_s(t_s.size() - 1) > start) out.push_back({0.0, start, t_s(t_s.size() - 1)});
  return out;
}

}  // namespace

std::vector<RateTableGyro> calibrate_rate_table(const calib::CalibrationInput& input,
                                                const RateTableProfile& profile) {
  std::vector<RateTableGyro> out;
  for (const auto& g : input.gyros) {
    RateTableGyro r;
    r.name = g.name;
    calib::Estimate scale, bias;
    try {
      if (!profile.steps.empty()) {
        r.steps = calib::fit_rate_steps(input.t_s, g.V, profile.steps);
        scale = r.steps->scale_V_per_dps;
        bias = r.steps->bias_V;
      } else {
        r.turns = calib::fit_turns(input.t_s, g.V, profile.turns,
                                   rests_between(input.t_s, profile.turns));
        scale = r.turns->scale_V_per_dps;
        bias = r.turns->bias_V;
      }
    } catch (const core::InputError& e) {
      throw core::InputError(g.name + ": " + e.what());
    }
    r.verdict = calib::judge(calib::scale_estimate(calib::ScaleMethod::least_squares, scale), bias,
                             g.datasheet);
    out.push_back(std::move(r));
  }
  return out;
}

double line_scale_truth_V_per_dps(double pivot_scale_V_per_dps, const sensors::GyroAxisSpec& axis,
                                  const std::vector<calib::RateStepWindow>& steps) {
  const double k3 = sensors::cubic_coefficient_per_dps2(axis);
  const double half_asymmetry = 0.5e-6 * axis.scale_asymmetry_ppm;
  double sx = 0.0, sy = 0.0, n = 0.0;
  for (const auto& w : steps) {
    sx += w.rate_dps;
    n += 1.0;
  }
  const double xm = n > 0.0 ? sx / n : 0.0;
  double sxx = 0.0, sxy = 0.0;
  for (const auto& w : steps) {
    const double x = w.rate_dps;
    const double y =
        (x + k3 * x * x * x) * (x >= 0.0 ? 1.0 + half_asymmetry : 1.0 - half_asymmetry);
    sy += y;
    sxx += (x - xm) * (x - xm);
    sxy += (x - xm) * y;
  }
  return sxx > 0.0 ? pivot_scale_V_per_dps * sxy / sxx : pivot_scale_V_per_dps;
}

double position_scale_truth_V_per_dps(double pivot_scale_V_per_dps,
                                      const sensors::GyroAxisSpec& axis,
                                      const sim::RateTableSpec& table) {
  const double k3 = sensors::cubic_coefficient_per_dps2(axis);
  const double r = table.turn_rate_dps, ramp = table.turn_ramp_s;
  const double hold = (360.0 * table.turns - r * ramp) / r;  // as sim's position mode has it
  return pivot_scale_V_per_dps * (1.0 + k3 * r * r * (hold + 0.625 * ramp) / (hold + ramp));
}

}  // namespace gyrorig::pipeline
