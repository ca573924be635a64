#pragma once
// The misalignment and cross-axis matrix of a board's gyros from rate-table mountings, the
// model V = K T omega + b of imu_tk and Kalibr (omega in the board's frame, T's rows the
// channels' sensing directions with their own element 1, K their scales), and the
// g-sensitivity where a board axis is mounted in both signs. docs/campaigns.md, "Figures of
// merit".
#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/estimate.hpp"

namespace gyrorig::calib {

// One channel's rate-step line on one mounting (rate_steps.hpp's scale and bias).
struct ChannelLine {
  double slope_V_per_dps = 0.0, slope_std_error_V_per_dps = 0.0;
  double bias_V = 0.0, bias_std_error_V = 0.0;
  // The bias' standard error's degrees of freedom (infinite: known): a few repeats' spread
  // gives its n - 1, which the g-sensitivity's interval carries (Welch-Satterthwaite).
  double bias_dof = std::numeric_limits<double>::infinity();
};

struct Mounting {
  std::string name;  // for the messages
  // The table's axis, a unit vector in the board's frame, pointing up (against gravity):
  // the table turning at +r turns the board at r times it, and the board feels +1 g along it.
  Eigen::Vector3d table_axis{0.0, 0.0, 1.0};
  std::vector<ChannelLine> channels;  // in the order of the channel list
};

struct GyroChannel {
  std::string name;
  int own_axis = 0;  // 0..2: the board axis the channel is meant to sense
};

struct ChannelMisalignment {
  std::string name;
  int own_axis = 0;
  // s = K t: dV/d omega over the board's axes (V per deg/s) by weighted least squares over
  // the mountings, with its covariance from the slopes' standard errors.
  Eigen::Vector3d sensitivity_V_per_dps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Estimate scale_V_per_dps;  // K, s along the own axis
  // t = s / K (own element exactly 1) and its standard errors (own: 0).
  Eigen::Vector3d T_row = Eigen::Vector3d::Zero();
  Eigen::Vector3d T_row_std_error = Eigen::Vector3d::Zero();
  // atan(t_j) toward each other axis j, in degrees; the own axis' is exactly 0.
  std::array<Estimate, 3> misalignment_deg;
  // (b(+u) - b(-u)) / (2 g) / K along each board axis u mounted in both signs, (deg/s)/g;
  // its dof the biases' by Welch-Satterthwaite, its interval Student's t.
  std::array<std::optional<Estimate>, 3> g_sensitivity_dps_per_g;
  // sum of the weighted squared slope residuals, mountings - 3 dof: near its dof when the
  // slopes' standard errors hold all that differs between mountings.
  double chi_square = 0.0;
  int dof = 0;
};

// Throws core::InputError for a table axis that is not a finite unit vector, a mounting
// without a line for each channel, a non-finite slope or bias, a standard error not finite
// and > 0, an own axis outside 0..2, duplicate channel or mounting names, and for mountings
// whose axes do not span 3-D, naming the board axis (or direction) they leave unobservable.
std::vector<ChannelMisalignment> fit_misalignment(const std::vector<Mounting>& mountings,
                                                  const std::vector<GyroChannel>& channels);

}  // namespace gyrorig::calib
