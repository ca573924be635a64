#include "json_write.hpp"

#include <charconv>

#include "gyrorig/core/error.hpp"
#include "gyrorig/sensors/sensors.hpp"

namespace gyrorig::io::detail {

using nlohmann::json;

void append_number(std::string& out, double v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), r.ptr);
}

void append_number(std::string& out, double v, int digits) {
  std::array<char, 40> buf{};
  const auto r =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, digits);
  out.append(buf.data(), r.ptr);
}

void non_finite_sample(const char* file, const std::string& column, std::size_t row, double v) {
  std::string text;
  append_number(text, v);
  throw core::InputError(core::Where{file, static_cast<int>(row + 2), column},
                         "the value is " + text +
                             ", not a finite number; a parameter drives this channel beyond "
                             "double range (a noise or drift term far above any real sensor's): "
                             "nothing is written");
}

json vec3(const std::array<double, 3>& v) { return json::array({v[0], v[1], v[2]}); }
json vec3(const Eigen::Vector3d& v) { return json::array({v[0], v[1], v[2]}); }

Eigen::Vector3d pivot_axis_I(const sim::RigSpec& rig) {
  return sensors::rotation_xyz_deg(rig.imu.mounting_rpy_deg).row(2).transpose();
}

}  // namespace gyrorig::io::detail
