#pragma once
// The parts of reading a sweep file that need its base scene (sweep_checks.cpp).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sweep/sweep_file.hpp"

namespace gyrorig::sweep::detail {

// The default objective (the first channel's least-squares error); InputError for a base
// scene without a calibrated gyro.
void default_objective(SweepSpec& s);

// The objective (absent: the default), resolved to a results column of s.channels.
void read_objective(SweepSpec& s, const YAML::Node& n);

// Every grid value and each sampled key at its median, applied to the base scene or the
// calibration options; an error names the sweep file's line and key.
void check_keys_on_base(const SweepSpec& s);

}  // namespace gyrorig::sweep::detail
