#include "tilt_inputs.hpp"

#include <cmath>

#include "gyrorig/core/error.hpp"

namespace gyrorig::pipeline {

namespace {

using core::InputError;
using core::Where;

int axis_index(const std::string& letter) {
  return letter == "x" ? 0 : letter == "y" ? 1 : letter == "z" ? 2 : -1;
}

// The board axis each accelerometer column senses, from recording.json's channels.
int column_axis(const io::RecordingMeta& meta, const std::string& meta_name,
                const std::string& column) {
  for (const auto& c : meta.channels) {
    if (c.column == column && c.kind == "accelerometer" && axis_index(c.axis) >= 0) {
      return axis_index(c.axis);
    }
  }
  throw InputError(Where{meta_name, 0, "channels"},
                   "no accelerometer channel with the column " + column +
                       " and its axis: the tilt reference needs to know which axis it senses");
}

// The squared residual scatter of the line of the pot on x, in deg^2 through its slope: what a
// reference's angle noise (with the pot's own) looks like at the holds.
double angle_scatter_deg2(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  const double b = sxy / sxx;
  return std::max(0.0, syy - b * sxy) / (n - 2.0) / (b * b);
}

}  // namespace

void apply_static_reference(calib::PotStaticTable& table, const io::RecordingMeta* meta,
                            const std::string& meta_name,
                            const std::optional<calib::SixPositionTable>& six,
                            const std::string& six_where) {
  const std::string reference =
      meta && meta->pot_static_reference ? *meta->pot_static_reference : "protractor";
  table.reference = reference;
  if (reference == "protractor") return;
  if (!table.accel) {
    throw InputError(Where{"pot_static.csv", 1, "<board>_accel_<axis>_V"},
                     meta_name + "'s pot_static_reference is " + reference +
                         ", but the table has no accelerometer columns");
  }
  calib::AccelHolds& h = *table.accel;
  if (h.V.size() != table.angle_deg.size()) {
    throw InputError(Where{h.where, 0, h.columns[0]}, "not one value per hold");
  }
  if (!six) {
    throw InputError(Where{six_where, 0, ""},
                     "not found: the accelerometer reference needs its six-position "
                     "pre-calibration");
  }
  for (int k = 0; k < 2; ++k)
    h.axis[static_cast<std::size_t>(k)] =
        column_axis(*meta, meta_name, h.columns[static_cast<std::size_t>(k)]);
  int handedness = 0;
  for (const auto& c : meta->channels) {
    if (c.kind != "gyro" || !c.calibrate || !c.pivot_axis_sign || axis_index(c.axis) < 0) continue;
    handedness =
        calib::tilt_handedness(std::min(h.axis[0], h.axis[1]), std::max(h.axis[0], h.axis[1]),
                               axis_index(c.axis), *c.pivot_axis_sign);
    if (h.axis[0] > h.axis[1]) handedness = -handedness;
    break;
  }
  if (handedness == 0) {
    throw InputError(Where{meta_name, 0, "channels"},
                     "no calibrated gyro with an axis and pivot_axis_sign across the "
                     "accelerometer's two axes: the swing plane's orientation is unknown");
  }
  const double lsb = meta->lsb_V.value_or(0.0);
  const calib::TiltReference t = calib::tilt_reference(h, *six, handedness, table.angle_deg, lsb);
  table.tilt = t;
  if (reference == "accelerometer") {
    table.reference_angle_deg = t.angle_deg;
    table.reference_systematic_deg = t.systematic_deg;
    return;
  }
  // both: per hold the two angles weighted by their scatter about the pot's line (each holds
  // the pot's own noise too, so neither is favoured by it).
  const double var_a = angle_scatter_deg2(t.angle_deg, table.pot_V);
  const double var_p = angle_scatter_deg2(table.angle_deg, table.pot_V);
  const double w_a = var_a + var_p > 0.0 ? var_p / (var_a + var_p) : 0.5;
  table.reference_angle_deg.clear();
  for (std::size_t i = 0; i < t.angle_deg.size(); ++i) {
    table.reference_angle_deg.push_back(w_a * t.angle_deg[i] + (1.0 - w_a) * table.angle_deg[i]);
  }
  table.reference_systematic_deg = w_a * t.systematic_deg;
}

std::vector<double> rest_correlation_times(const std::vector<std::string>& columns,
                                           const std::map<std::string, Eigen::VectorXd>& recorded,
                                           const Eigen::VectorXd& t_s,
                                           const std::vector<calib::TimeWindow>& rest) {
  // The zero bias' own pooling: each rest window's tau weighted by its share of the samples.
  std::vector<std::vector<Eigen::Index>> windows;
  for (const calib::TimeWindow& w : rest) windows.push_back(calib::samples_in_windows(t_s, {w}));
  std::vector<double> out;
  for (const std::string& name : columns) {
    const auto it = recorded.find(name);
    out.push_back(it == recorded.end()
                      ? 1.0
                      : calib::estimate_zero_bias(it->second, windows, 0.0).tau_samples);
  }
  return out;
}

}  // namespace gyrorig::pipeline
