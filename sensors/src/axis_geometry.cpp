#include <Eigen/Geometry>

#include "gyrorig/sensors/sensors.hpp"

namespace gyrorig::sensors {

Eigen::Matrix3d rotation_xyz_deg(const std::array<double, 3>& a) {
  const double r = 1.0 / kDegPerRad;
  return (Eigen::AngleAxisd(a[0] * r, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(a[1] * r, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[2] * r, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Eigen::Vector3d sensing_vector(int sense_axis, const std::array<double, 3>& cross_axis_pct,
                               const std::array<double, 3>& misalignment_deg) {
  Eigen::Vector3d chip(cross_axis_pct[0], cross_axis_pct[1], cross_axis_pct[2]);
  chip *= 0.01;
  chip[sense_axis] = 1.0;
  // Exact zeros when nothing is misaligned, so an ideal axis senses exactly one component.
  if (misalignment_deg == std::array<double, 3>{0.0, 0.0, 0.0}) return chip;
  return rotation_xyz_deg(misalignment_deg) * chip;
}

}  // namespace gyrorig::sensors
