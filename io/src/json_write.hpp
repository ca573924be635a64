#pragma once
// Writing numbers and small vectors the same way in every file (private to io/).
#include <Eigen/Core>
#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "gyrorig/sensors/suite_spec.hpp"
#include "gyrorig/sim/rig_spec.hpp"

namespace gyrorig::io::detail {

inline const char* const kAxis[] = {"x", "y", "z"};

// Shortest text that reads back as the same double, independent of the locale: values on the
// ADC grid come back exactly.
void append_number(std::string& out, double v);
nlohmann::json filter_json(const sensors::FilterSpec& f);
nlohmann::json vec3(const std::array<double, 3>& v);
nlohmann::json vec3(const Eigen::Vector3d& v);
// Pivot axis (z of the arm frame B) in the board frame I: the third row of R_BI.
Eigen::Vector3d pivot_axis_I(const sim::RigSpec& rig);

}  // namespace gyrorig::io::detail
