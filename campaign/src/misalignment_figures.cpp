#include "gyrorig/campaign/misalignment_figures.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "gyrorig/campaign/combine.hpp"

namespace gyrorig::campaign {

namespace {

// The session's line of one gyro against the table's rate (the mounting's sign put back:
// the combined slopes are per deg/s along the board's own +axis).
calib::ChannelLine session_line(const GyroFigures& g, std::size_t session, int sign) {
  for (std::size_t k = 0; k < g.own_sessions.size(); ++k) {
    if (g.own_sessions[k] != session) continue;
    const TableFigures& f = g.per_session[k];
    return {sign * f.zero_rate_scale_V_per_dps.value, f.zero_rate_scale_V_per_dps.std_error(),
            f.bias_V.value, f.bias_V.std_error(), f.bias_V.dof()};
  }
  for (const CrossAxis& x : g.cross_axis) {
    if (x.session != session) continue;
    return {sign * x.slope_V_per_dps.value, x.slope_V_per_dps.std_error(), x.bias_V.value,
            x.bias_V.std_error(), x.bias_V.dof()};
  }
  return {};  // not logged in that session: fit_misalignment refuses the zero error
}

const TableGyroFit* first_fit(const std::vector<TrialOutcome>& outcomes,
                              const std::string& channel) {
  for (const auto& t : outcomes) {
    for (const auto& g : t.table) {
      if (g.channel == channel) return &g;
    }
  }
  return nullptr;
}

}  // namespace

MisalignmentFigures misalignment_figures(const CampaignSpec& spec,
                                         const std::vector<TrialOutcome>& outcomes,
                                         const std::vector<GyroFigures>& table) {
  MisalignmentFigures m;
  std::set<std::size_t> sessions;
  std::set<int> axes;
  for (const auto& t : outcomes) {
    if (t.table.empty()) continue;
    sessions.insert(t.id.session);
    axes.insert(sim::table_axis_index(spec.sessions[t.id.session].mounting));
  }
  if (table.empty() || axes.size() < 2) {
    m.not_determined = "not determined: mountings along one axis only";
    return m;
  }
  std::vector<calib::GyroChannel> channels;
  for (const auto& g : table) {
    if (g.combined.zero_rate_scale_V_per_dps.count == 0) {
      m.not_determined = "not determined: " + g.channel + " has no mounting along its own axis";
      return m;
    }
    channels.push_back({g.channel, g.axis});
  }
  std::vector<calib::Mounting> mountings;
  for (std::size_t s : sessions) {
    const sim::TableAxis a = spec.sessions[s].mounting;
    const int sign = sim::table_axis_sign(a);
    calib::Mounting mt;
    mt.name = spec.sessions[s].name;
    mt.table_axis = Eigen::Vector3d::Zero();
    mt.table_axis(sim::table_axis_index(a)) = sign;
    for (const auto& g : table) mt.channels.push_back(session_line(g, s, sign));
    mountings.push_back(std::move(mt));
  }
  m.channels = calib::fit_misalignment(mountings, channels);
  // The board rides the platter, whose axis cones about the spindle's by the table's stated
  // wobble: each mounting's axis is off by up to that, a bias the slopes' errors do not hold
  // (the y gyro toward z came out 0.015 to 0.021 degrees high on four seeds of six short
  // mountings against the shipped table's 0.02). Taken as a rectangular bound, w / sqrt(3).
  double wobble_deg = 0.0;
  for (std::size_t s : sessions) {
    wobble_deg = std::max(wobble_deg, spec.sessions[s].loaded.table->wobble_deg);
  }
  const double u_wobble_deg = wobble_deg / std::sqrt(3.0);
  for (auto& c : m.channels) {
    for (auto& a : c.misalignment_deg) {
      if (!(a.std_error > 0.0)) continue;  // the own axis: exactly 0
      a.std_error = std::hypot(a.std_error, u_wobble_deg);
      a.ci95_lo = a.value - 1.959963984540054 * a.std_error;
      a.ci95_hi = a.value + 1.959963984540054 * a.std_error;
      a.uncertainty += "; the table's wobble, rectangular";
    }
  }
  for (const auto& g : table) {
    const TableGyroFit* f = first_fit(outcomes, g.channel);
    m.truth_T_row.push_back(f->truth_axis.T_row);
    m.truth_g_sensitivity_dps_per_g.push_back(f->truth_axis.g_sensitivity_dps_per_g);
  }
  return m;
}

}  // namespace gyrorig::campaign
