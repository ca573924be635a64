#include "gyrorig/sweep/design.hpp"

#include "gyrorig/core/interrupt.hpp"

namespace gyrorig::sweep {

namespace {

UnitDesign sample_rows(const SweepSpec& spec, std::optional<MorrisDesign>& morris) {
  const auto& s = spec.sample;
  const std::size_t d = s.params.size();
  switch (s.method) {
    case SampleMethod::kLhs:
      return latin_hypercube(s.count, d, s.seed);
    case SampleMethod::kSobol:
      return saltelli_design(s.count, d);
    case SampleMethod::kMorris:
      morris = morris_design(s.count, d, s.levels, s.seed);
      return morris->rows;
    default:
      return UnitDesign(1);  // one point: the base values
  }
}

}  // namespace

Design make_design(const SweepSpec& spec) {
  Design d;
  for (const auto& k : spec.grid) d.keys.push_back(k.key);
  for (const auto& k : spec.sample.params) d.keys.push_back(k.key);
  std::vector<std::size_t> sizes;
  for (const auto& k : spec.grid) sizes.push_back(k.values.values.size());
  const auto grid = grid_indices(sizes);
  d.sample_rows = sample_rows(spec, d.morris);
  d.grid_points = grid.size();
  d.sample_points = d.sample_rows.size();
  d.points.reserve(d.grid_points * d.sample_points);
  for (const auto& u : d.sample_rows) {
    for (const auto& g : grid) {
      // A million points take seconds: Ctrl-C and SIGTERM are honoured meanwhile.
      if (d.points.size() % 65536 == 0) core::throw_if_interrupted();
      std::vector<std::string> values;
      for (std::size_t k = 0; k < spec.grid.size(); ++k) {
        values.push_back(spec.grid[k].values.text_of(g[k]));
      }
      for (std::size_t k = 0; k < spec.sample.params.size(); ++k) {
        values.push_back(spec.sample.params[k].values.text_at(u[k]));
      }
      d.points.push_back(std::move(values));
    }
  }
  return d;
}

}  // namespace gyrorig::sweep
