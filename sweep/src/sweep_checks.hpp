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

// The few values of a key that stand for all it takes, so that a key of a million values is
// applied to the base scene a handful of times, not a million (5.6 ms each). A scene key or
// calibration option takes an interval (a range, a sensitivity's without 0, a count's whole
// numbers) or a set of words, so a list or a range is represented by its smallest and largest
// number, its first fraction, a 0 in it and each distinct word; uniform and log_uniform by
// both ends, the median and 0 when it lies inside; a normal, whose tails pass any bound, by
// its mean only (a draw the scene refuses is a failed case).
std::vector<std::string> probe_values(const Distribution& d);

// Each key at its probe_values, applied to the base scene or the calibration options; an
// error names the sweep file's line and key. Polls the interrupt flag between values.
void check_keys_on_base(const SweepSpec& s);

}  // namespace gyrorig::sweep::detail
