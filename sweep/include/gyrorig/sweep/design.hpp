#pragma once
// The design points of a sweep: every value of every varied key, in a fixed order. Point p is
// sample row s = p / G crossed with grid combination g = p % G (G grid combinations); the
// keys are the grid's in written order, then the sample's.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/sweep/samplers.hpp"
#include "gyrorig/sweep/sweep_file.hpp"

namespace gyrorig::sweep {

struct Design {
  std::vector<std::string> keys;                 // grid keys, then sample keys
  std::vector<std::vector<std::string>> points;  // per point, each key's value as --set text
  std::size_t grid_points = 1, sample_points = 1;
  UnitDesign sample_rows;  // the sample's unit points, one per sample row (Morris: its rows)
  std::optional<MorrisDesign> morris;

  std::size_t point(std::size_t sample_row, std::size_t grid) const {
    return sample_row * grid_points + grid;
  }
};

Design make_design(const SweepSpec& spec);

}  // namespace gyrorig::sweep
